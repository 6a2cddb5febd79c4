// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Quad mesh extraction from the integer iso-lines of a seamless integer-grid
// parametrization, after the idea of Ebke, Bommes, Chen and Kobbelt, "QEx: Robust quad mesh
// extraction" (SIGGRAPH Asia 2013), in a simpler implementation of our own. The algorithm is
// described with `extract_quad_mesh()`.

#ifndef CGAL_CONSISTENT_CROSS_FIELDS_QUAD_EXTRACTION_H
#define CGAL_CONSISTENT_CROSS_FIELDS_QUAD_EXTRACTION_H

#include <CGAL/Consistent_cross_fields/exceptions.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <CGAL/Consistent_cross_fields/Seamless_parametrization.h>
#include <CGAL/Consistent_cross_fields/internal/Boundary_ears.h>
#include <CGAL/Consistent_cross_fields/internal/Quad_hole_filling.h>
#include <CGAL/Consistent_cross_fields/Triangle_mesh_arrays.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/properties.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <map>
#include <vector>

namespace CGAL {
namespace Consistent_cross_fields {

/// \ingroup PkgConsistentCrossFieldsRef
/// What `extract_quad_mesh()` did, and what went wrong.
///
/// Irregular vertices are counted on the output mesh: an interior vertex is irregular if its
/// valence is not 4, a boundary vertex if its valence is not 3 (the valence at a straight
/// boundary). Corners of the boundary (valence 2, or 4 at a concave corner) therefore count
/// as irregular.
struct Quad_extraction_report
{
  int quads = 0;              ///< faces written
  int grid_points = 0;        ///< vertices written
  int irregular_vertices = 0; ///< interior vertices of valence != 4, boundary ones of valence != 3
  int flipped_triangles = 0;  ///< input faces of non-positive parameter area (skipped)
  int failed_traces = 0;      ///< directions whose iso-line trace failed (see `extract_quad_mesh()`)
  int dropped_faces = 0;      ///< face loops that were not written: open, not quads, or not manifold
  /// holes (boundary loops away from the input's boundary, left by the failures above)
  /// closed with quads between their vertices
  int filled_holes = 0;
  int hole_quads = 0;         ///< the quads added to close the `filled_holes`
  int open_holes = 0;         ///< holes left open: odd length, too long, or no quadrangulation without inversion

  /// no failed trace, no dropped face, no flipped triangle
  bool valid() const { return failed_traces == 0 && dropped_faces == 0 && flipped_triangles == 0; }

  /// a one-line summary of what went wrong, empty if `valid()`
  std::string message() const
  {
    std::string s;
    auto add = [&s](int n, const char* what) {
      if(n == 0) return;
      if(!s.empty()) s += "; ";
      s += std::to_string(n) + " " + what;
    };
    add(flipped_triangles, "flipped triangle(s) skipped");
    add(failed_traces, "iso-line trace(s) failed");
    add(dropped_faces, "face loop(s) dropped");
    if(filled_holes > 0)
      add(filled_holes, ("hole(s) closed with " + std::to_string(hole_quads) + " quad(s)").c_str());
    add(open_holes, "hole(s) left open");
    return s;
  }
};

namespace internal {

/// one outgoing direction of a grid point: where its trace starts
struct Quad_extraction_direction
{
  enum Kind { INTERIOR = 0, EDGE = 1, VERTEX = 2, ALONG = 3 };
  int face;        // the face the trace starts in
  double ou, ov;   // the grid point in the chart of `face` (integers)
  signed char d;   // axis direction in the chart of `face`: R^d (1, 0)
  signed char kind;
  signed char idx; // EDGE, ALONG: edge index in `face`; VERTEX: corner index in `face`
};

class Quad_extractor
{
  typedef Quad_extraction_direction Dir;
  typedef CGAL::Exact_predicates_inexact_constructions_kernel::Point_2 Point_2;

public:
  enum Point_kind { ON_VERTEX = 0, ON_EDGE = 1, IN_FACE = 2 };

  Quad_extractor(const Triangle_mesh_arrays& m, const Seamless_parametrization& p) : m_(m), p_(p)
  {
    if(p.number_of_faces() != m.number_of_faces() ||
       static_cast<int>(p.edge_rotation.size()) != m.number_of_faces())
      throw Invalid_input("extract_quad_mesh: the parametrization does not match the mesh");
    nf_ = m.number_of_faces();
    trace_cap_ = static_cast<int>(std::min(3. * nf_ + 16., 4096. + 64. * std::sqrt(double(nf_))));
  }

  Quad_extraction_report report;

  // results, read by extract_quad_mesh()
  struct Out_vertex { Eigen::Vector3d position; int source; bool on_boundary; };
  std::vector<Out_vertex> out_vertices;
  std::vector<std::array<int, 4> > out_quads;

  void run()
  {
    setup_faces();
    find_grid_points();
    build_directions();
    trace_all();
    build_faces();
  }

private:
  const Triangle_mesh_arrays& m_;
  const Seamless_parametrization& p_;
  int nf_ = 0;
  int trace_cap_ = 0;

  std::vector<char> usable_;              // per face: positive parameter area
  std::vector<char> on_ear_;              // per face edge: the neighbor is an ear flat on its boundary line
  std::vector<signed char> rot_;          // per face edge: rotation of the transition
  std::vector<std::array<double, 2> > tr_; // per face edge: translation of the transition
  std::vector<int> vertex_corner_;        // per vertex: 3 f + c of an incident (usable) face

  // grid points
  std::vector<signed char> gp_kind_;
  std::vector<int> gp_ref_;             // vertex, 3 f + i (owner edge) or face
  std::vector<std::array<double, 2> > gp_uv_; // in the chart of the face of gp_ref_ (not for vertices)
  std::vector<Eigen::Vector3d> gp_pos_;
  std::vector<int> vertex_gp_;
  struct Key { long long id; double u, v; int gp; };
  std::vector<Key> keys_;               // edge and face points, sorted

  // directions, CSR by grid point
  std::vector<int> dir_begin_;
  std::vector<Dir> dirs_;
  std::vector<char> outside_;           // the gap after this direction (counterclockwise) is outside
  std::vector<int> dir_gp_;

  // traces
  std::vector<int> arrival_;            // global index of the reverse direction at arrival, or -1

  // ---------------------------------------------------------------------------------------
  static void axis(int d, double& x, double& y)
  {
    switch(d & 3) {
    case 0: x = 1; y = 0; break;
    case 1: x = 0; y = 1; break;
    case 2: x = -1; y = 0; break;
    default: x = 0; y = -1; break;
    }
  }

  const std::array<double, 2>& uv(int f, int c) const { return p_.uv[f][c]; }

  bool usable_neighbor(int f, int i) const
  {
    const int g = m_.neighbor[f][i];
    return g >= 0 && usable_[g];
  }

  // x_g = R^r x_f + t across edge i of f
  void transform(int f, int i, double& u, double& v) const
  {
    const std::array<double, 2> x = Seamless_parametrization::rotate({u, v}, rot_[3 * f + i]);
    u = x[0] + tr_[3 * f + i][0];
    v = x[1] + tr_[3 * f + i][1];
  }

  static CGAL::Orientation orient(const std::array<double, 2>& a, const std::array<double, 2>& b,
                                  double qu, double qv)
  {
    return CGAL::orientation(Point_2(a[0], a[1]), Point_2(b[0], b[1]), Point_2(qu, qv));
  }

  static bool is_integer(double x) { return std::floor(x) == x; }

  void setup_faces()
  {
    usable_.assign(nf_, 0);
    for(int f = 0; f < nf_; ++f) {
      usable_[f] = p_.doubled_parameter_area(f) > 0.;
      if(!usable_[f] && !is_flat_boundary_ear(m_, p_.uv[f], f)) ++report.flipped_triangles;
    }
    on_ear_.assign(3 * nf_, 0);
    for(int f = 0; f < nf_; ++f)
      for(int i = 0; i < 3; ++i) {
        const int g = m_.neighbor[f][i];
        on_ear_[3 * f + i] = usable_[f] && g >= 0 && !usable_[g] && is_flat_boundary_ear(m_, p_.uv[g], g) &&
                             ear_tip(m_, g) == (m_.neighbor_edge[f][i] + 2) % 3;
      }
    rot_.assign(3 * nf_, 0);
    tr_.assign(3 * nf_, {0., 0.});
    for(int f = 0; f < nf_; ++f)
      for(int i = 0; i < 3; ++i) {
        const int g = m_.neighbor[f][i];
        if(g < 0) continue;
        const int j = m_.neighbor_edge[f][i];
        const int r = ((p_.edge_rotation[f][i] % 4) + 4) % 4;
        rot_[3 * f + i] = static_cast<signed char>(r);
        // the vertex at corner i of f is at corner j+1 of g
        const std::array<double, 2> x = Seamless_parametrization::rotate(uv(f, i), r);
        const std::array<double, 2>& y = uv(g, (j + 1) % 3);
        tr_[3 * f + i] = {y[0] - x[0], y[1] - x[1]};
      }
    const int nv = m_.number_of_vertices();
    vertex_corner_.assign(nv, -1);
    for(int f = 0; f < nf_; ++f)
      for(int c = 0; c < 3; ++c) {
        const int v = m_.faces[f][c];
        if(vertex_corner_[v] < 0 || (usable_[f] && !usable_[vertex_corner_[v] / 3]))
          vertex_corner_[v] = 3 * f + c;
      }
  }

  int add_point(int kind, int ref, double u, double v, const Eigen::Vector3d& pos)
  {
    const int id = static_cast<int>(gp_kind_.size());
    gp_kind_.push_back(static_cast<signed char>(kind));
    gp_ref_.push_back(ref);
    gp_uv_.push_back({u, v});
    gp_pos_.push_back(pos);
    return id;
  }

  Eigen::Vector3d world(int v) const { return m_.to_world(m_.points[v]); }

  // The point at t (from corner i to corner i+1) of edge i of f, whose neighbor is an ear flat
  // on its boundary line: the point of the ear's boundary edges at the same place of the line.
  Eigen::Vector3d on_ear(int f, int i, double t) const
  {
    const int g = m_.neighbor[f][i], j = m_.neighbor_edge[f][i];
    const std::array<double, 2>&a = uv(g, (j + 1) % 3), &b = uv(g, j), &tip = uv(g, (j + 2) % 3);
    const int k = a[0] == b[0] ? 1 : 0; // the coordinate along the line
    const double s = (tip[k] - a[k]) / (b[k] - a[k]); // where the tip is, in (0, 1)
    const Eigen::Vector3d A = world(m_.faces[g][(j + 1) % 3]), B = world(m_.faces[g][j]),
                          T = world(m_.faces[g][(j + 2) % 3]);
    return t <= s ? A + (t / s) * (T - A) : T + ((t - s) / (1. - s)) * (B - T);
  }

  void find_grid_points()
  {
    const int nv = m_.number_of_vertices();
    vertex_gp_.assign(nv, -1);
    for(int v = 0; v < nv; ++v) {
      const int fc = vertex_corner_[v];
      if(fc < 0 || !usable_[fc / 3]) continue;
      const std::array<double, 2>& x = uv(fc / 3, fc % 3);
      if(is_integer(x[0]) && is_integer(x[1]))
        vertex_gp_[v] = add_point(ON_VERTEX, v, x[0], x[1], world(v));
    }
    // edges
    for(int f = 0; f < nf_; ++f) {
      if(!usable_[f]) continue;
      for(int i = 0; i < 3; ++i) {
        if(usable_neighbor(f, i) && m_.neighbor[f][i] < f) continue;
        const std::array<double, 2>& a = uv(f, i);
        const std::array<double, 2>& b = uv(f, (i + 1) % 3);
        const int k = std::abs(b[0] - a[0]) >= std::abs(b[1] - a[1]) ? 0 : 1; // dominant axis
        const double lo = std::min(a[k], b[k]), hi = std::max(a[k], b[k]);
        const Eigen::Vector3d A = world(m_.faces[f][i]), B = world(m_.faces[f][(i + 1) % 3]);
        for(double s = std::floor(lo) + 1; s < hi; s += 1.) {
          const double t = (s - a[k]) / (b[k] - a[k]);
          const double o = std::round(a[1 - k] + t * (b[1 - k] - a[1 - k]));
          const double u = k == 0 ? s : o, v = k == 0 ? o : s;
          if(orient(a, b, u, v) != CGAL::COLLINEAR) continue;
          const int id = add_point(ON_EDGE, 3 * f + i, u, v, on_ear_[3 * f + i] ? on_ear(f, i, t) : (1. - t) * A + t * B);
          keys_.push_back({nf_ + 3LL * f + i, u, v, id});
        }
      }
    }
    // faces: scan the integer rows of the triangle
    for(int f = 0; f < nf_; ++f) {
      if(!usable_[f]) continue;
      const std::array<double, 2>& a = uv(f, 0);
      const std::array<double, 2>& b = uv(f, 1);
      const std::array<double, 2>& c = uv(f, 2);
      const double vlo = std::min({a[1], b[1], c[1]}), vhi = std::max({a[1], b[1], c[1]});
      const double det = p_.doubled_parameter_area(f);
      for(double y = std::ceil(vlo); y <= vhi; y += 1.) {
        double ulo = HUGE_VAL, uhi = -HUGE_VAL;
        for(int i = 0; i < 3; ++i) {
          const std::array<double, 2>& s = uv(f, i);
          const std::array<double, 2>& e = uv(f, (i + 1) % 3);
          if(y < std::min(s[1], e[1]) || y > std::max(s[1], e[1])) continue;
          double x0 = s[0], x1 = e[0];
          if(s[1] != e[1]) x0 = x1 = s[0] + (y - s[1]) * (e[0] - s[0]) / (e[1] - s[1]);
          ulo = std::min({ulo, x0, x1});
          uhi = std::max({uhi, x0, x1});
        }
        if(!(ulo <= uhi)) continue;
        for(double x = std::floor(ulo) - 1; x <= std::ceil(uhi) + 1; x += 1.) {
          if(orient(a, b, x, y) != CGAL::LEFT_TURN || orient(b, c, x, y) != CGAL::LEFT_TURN ||
             orient(c, a, x, y) != CGAL::LEFT_TURN)
            continue;
          // barycentric coordinates
          const double l1 = ((x - a[0]) * (c[1] - a[1]) - (y - a[1]) * (c[0] - a[0])) / det;
          const double l2 = ((b[0] - a[0]) * (y - a[1]) - (b[1] - a[1]) * (x - a[0])) / det;
          const Eigen::Vector3d pos = (1. - l1 - l2) * world(m_.faces[f][0]) +
                                      l1 * world(m_.faces[f][1]) + l2 * world(m_.faces[f][2]);
          const int id = add_point(IN_FACE, f, x, y, pos);
          keys_.push_back({f, x, y, id});
        }
      }
    }
    std::sort(keys_.begin(), keys_.end(), [](const Key& p, const Key& q) {
      return p.id != q.id ? p.id < q.id : (p.u != q.u ? p.u < q.u : p.v < q.v);
    });
  }

  int find_key(long long id, double u, double v) const
  {
    const Key k{id, u, v, -1};
    auto it = std::lower_bound(keys_.begin(), keys_.end(), k, [](const Key& p, const Key& q) {
      return p.id != q.id ? p.id < q.id : (p.u != q.u ? p.u < q.u : p.v < q.v);
    });
    if(it == keys_.end() || it->id != id || it->u != u || it->v != v) return -1;
    return it->gp;
  }

  // Is axis direction d in the sector of face f at corner c? Half-open [a, b), closed [a, b]
  // when the face across b is missing or flipped.
  bool in_sector(int f, int c, int d) const
  {
    const std::array<double, 2>& o = uv(f, c);
    const std::array<double, 2>& pa = uv(f, (c + 1) % 3);
    const std::array<double, 2>& pb = uv(f, (c + 2) % 3);
    const double ax = pa[0] - o[0], ay = pa[1] - o[1], bx = pb[0] - o[0], by = pb[1] - o[1];
    double ex, ey;
    axis(d, ex, ey);
    const double cae = ax * ey - ay * ex, ceb = ex * by - ey * bx;
    if(cae > 0 && ceb > 0) return true;
    if(cae == 0 && ax * ex + ay * ey > 0) return true;
    if(ceb == 0 && bx * ex + by * ey > 0) return !usable_neighbor(f, (c + 2) % 3);
    return false;
  }

  void push_dir(int face, double ou, double ov, int d, int kind, int idx)
  {
    dirs_.push_back({face, ou, ov, static_cast<signed char>(d & 3), static_cast<signed char>(kind),
                     static_cast<signed char>(idx)});
    outside_.push_back(0);
  }

  void build_directions()
  {
    const int ngp = static_cast<int>(gp_kind_.size());
    dir_begin_.assign(ngp + 1, 0);
    dirs_.reserve(4 * ngp);
    outside_.reserve(4 * ngp);
    std::vector<std::array<int, 2> > fan;
    std::vector<char> fan_usable;
    for(int gp = 0; gp < ngp; ++gp) {
      dir_begin_[gp] = static_cast<int>(dirs_.size());
      if(gp_kind_[gp] == IN_FACE) {
        const int f = gp_ref_[gp];
        for(int d = 0; d < 4; ++d) push_dir(f, gp_uv_[gp][0], gp_uv_[gp][1], d, Dir::INTERIOR, -1);
      } else if(gp_kind_[gp] == ON_EDGE) {
        const int f = gp_ref_[gp] / 3, k = gp_ref_[gp] % 3;
        const std::array<double, 2>& a = uv(f, k);
        const std::array<double, 2>& b = uv(f, (k + 1) % 3);
        const bool other = usable_neighbor(f, k);
        // the 4 axis directions in the chart of f; those into a missing face are left out
        int valid[4], first = 0;
        for(int d = 0; d < 4; ++d) {
          double ex, ey;
          axis(d, ex, ey);
          const double cr = (b[0] - a[0]) * ey - (b[1] - a[1]) * ex;
          valid[d] = cr >= 0 ? 1 : (other ? 1 : 0);
        }
        bool all = valid[0] && valid[1] && valid[2] && valid[3];
        if(!all)
          for(int d = 0; d < 4; ++d)
            if(valid[d] && !valid[(d + 3) % 4]) first = d;
        int count = 0;
        for(int s = 0; s < 4; ++s) {
          const int d = (first + s) % 4;
          if(!valid[d]) continue;
          double ex, ey;
          axis(d, ex, ey);
          const double cr = (b[0] - a[0]) * ey - (b[1] - a[1]) * ex;
          double u = gp_uv_[gp][0], v = gp_uv_[gp][1];
          if(cr > 0) push_dir(f, u, v, d, Dir::EDGE, k);
          else if(cr == 0) push_dir(f, u, v, d, Dir::ALONG, k);
          else {
            transform(f, k, u, v);
            push_dir(m_.neighbor[f][k], u, v, d + rot_[3 * f + k], Dir::EDGE, m_.neighbor_edge[f][k]);
          }
          ++count;
        }
        if(!all && count > 0) outside_.back() = 1;
      } else {
        // the fan of the vertex, counterclockwise, starting after a gap if there is one
        const int v = gp_ref_[gp];
        fan.clear();
        fan_usable.clear();
        int f = vertex_corner_[v] / 3, c = vertex_corner_[v] % 3;
        const int f0 = f, c0 = c;
        bool boundary = false;
        for(int step = 0; step <= nf_; ++step) { // clockwise to the boundary
          const int g = m_.neighbor[f][c];
          if(g < 0) { boundary = true; break; }
          c = (m_.neighbor_edge[f][c] + 1) % 3;
          f = g;
          if(f == f0 && c == c0) break;
        }
        const int fs = f, cs = c;
        for(int step = 0; step <= nf_; ++step) { // counterclockwise
          fan.push_back({f, c});
          fan_usable.push_back(usable_[f]);
          const int i = (c + 2) % 3, g = m_.neighbor[f][i];
          if(g < 0) break;
          c = m_.neighbor_edge[f][i];
          f = g;
          if(f == fs && c == cs) break;
        }
        bool gap = boundary;
        if(!boundary) {
          const auto it = std::find(fan_usable.begin(), fan_usable.end(), 0);
          if(it != fan_usable.end()) {
            const std::ptrdiff_t r = (it - fan_usable.begin() + 1) % fan.size();
            std::rotate(fan.begin(), fan.begin() + r, fan.end());
            std::rotate(fan_usable.begin(), fan_usable.begin() + r, fan_usable.end());
            gap = true;
          }
        }
        const bool gap_at_start = gap;
        gap = false;
        bool any = false;
        for(std::size_t s = 0; s < fan.size(); ++s) {
          if(!fan_usable[s]) { gap = true; continue; }
          const int g = fan[s][0], cg = fan[s][1];
          bool in[4];
          for(int d = 0; d < 4; ++d) in[d] = in_sector(g, cg, d);
          int first = -1;
          for(int d = 0; d < 4; ++d)
            if(in[d] && !in[(d + 3) % 4]) first = d;
          if(first < 0) continue;
          for(int t = 0; t < 4 && in[(first + t) % 4]; ++t) {
            if(gap && any) outside_.back() = 1;
            gap = false;
            push_dir(g, uv(g, cg)[0], uv(g, cg)[1], first + t, Dir::VERTEX, cg);
            any = true;
          }
        }
        if(any && (gap || gap_at_start)) outside_.back() = 1;
      }
    }
    dir_begin_[ngp] = static_cast<int>(dirs_.size());
    dir_gp_.resize(dirs_.size());
    for(int gp = 0; gp < ngp; ++gp)
      for(int k = dir_begin_[gp]; k < dir_begin_[gp + 1]; ++k) dir_gp_[k] = gp;
  }

  // the local index of direction (face, d) at grid point gp, or -1
  int find_dir(int gp, int face, int d) const
  {
    if(gp < 0) return -1;
    for(int k = dir_begin_[gp]; k < dir_begin_[gp + 1]; ++k)
      if(dirs_[k].face == face && dirs_[k].d == (d & 3)) return k - dir_begin_[gp];
    return -1;
  }

  // The trace arrives at q if q is in the closed triangle f; then gp/k are the arrival grid
  // point and the local index of the reverse direction there. Returns 0 if q is not in f,
  // 1 on success and -1 if q is in f but the arrival cannot be identified.
  int arrive(int f, double qu, double qv, int d, int& gp, int& k) const
  {
    CGAL::Orientation o[3];
    int zeros = 0;
    for(int i = 0; i < 3; ++i) {
      o[i] = orient(uv(f, i), uv(f, (i + 1) % 3), qu, qv);
      if(o[i] == CGAL::RIGHT_TURN) return 0;
      if(o[i] == CGAL::COLLINEAR) ++zeros;
    }
    const int rd = (d + 2) & 3;
    if(zeros == 0) {
      gp = find_key(f, qu, qv);
      k = find_dir(gp, f, rd);
    } else if(zeros == 1) {
      const int i = o[0] == CGAL::COLLINEAR ? 0 : (o[1] == CGAL::COLLINEAR ? 1 : 2);
      const bool other = usable_neighbor(f, i);
      const int g = m_.neighbor[f][i];
      int owner = f, oi = i;
      double u = qu, v = qv;
      if(other && g < f) {
        owner = g;
        oi = m_.neighbor_edge[f][i];
        transform(f, i, u, v);
      }
      gp = find_key(nf_ + 3LL * owner + oi, u, v);
      const std::array<double, 2>& a = uv(f, i);
      const std::array<double, 2>& b = uv(f, (i + 1) % 3);
      double ex, ey;
      axis(rd, ex, ey);
      const double cr = (b[0] - a[0]) * ey - (b[1] - a[1]) * ex;
      if(cr > 0) k = find_dir(gp, f, rd);
      else if(cr < 0) k = other ? find_dir(gp, g, rd + rot_[3 * f + i]) : -1;
      else k = find_dir(gp, owner, owner == f ? rd : rd + rot_[3 * f + i]);
    } else if(zeros == 2) {
      // corner c between the two collinear edges (c - 1) and c
      int c = 0;
      for(int i = 0; i < 3; ++i)
        if(o[i] == CGAL::COLLINEAR && o[(i + 2) % 3] == CGAL::COLLINEAR) c = i;
      gp = vertex_gp_[m_.faces[f][c]];
      if(in_sector(f, c, rd)) k = find_dir(gp, f, rd);
      else {
        const int i = (c + 2) % 3;
        if(!usable_neighbor(f, i)) return -1;
        const int g = m_.neighbor[f][i], cg = m_.neighbor_edge[f][i];
        const int dg = rd + rot_[3 * f + i];
        k = in_sector(g, cg, dg) ? find_dir(gp, g, dg) : -1;
      }
    } else {
      return -1;
    }
    return (gp >= 0 && k >= 0) ? 1 : -1;
  }

  // The line passes through corner c of f: find the face of the fan around that vertex whose
  // sector contains the direction (transforming o, q and d into its chart).
  bool pass_vertex(int& f, int& c, double& ou, double& ov, double& qu, double& qv, int& d) const
  {
    for(int ccw = 1; ccw >= 0; --ccw) {
      int g = f, cg = c, dg = d;
      double a = ou, b = ov, x = qu, y = qv;
      for(int step = 0; step <= nf_; ++step) {
        const int i = ccw ? (cg + 2) % 3 : cg;
        if(!usable_neighbor(g, i)) break;
        transform(g, i, a, b);
        transform(g, i, x, y);
        dg = (dg + rot_[3 * g + i]) & 3;
        const int h = m_.neighbor[g][i], j = m_.neighbor_edge[g][i];
        cg = ccw ? j : (j + 1) % 3;
        g = h;
        if(g == f && cg == c) return false;
        if(in_sector(g, cg, dg)) {
          f = g; c = cg; ou = a; ov = b; qu = x; qv = y; d = dg;
          return true;
        }
      }
    }
    return false;
  }

  // trace direction s; returns the global index of the reverse direction at arrival, or -1
  int trace(const Dir& s) const
  {
    int f = s.face, d = s.d, kind = s.kind, idx = s.idx;
    double ou = s.ou, ov = s.ov, ex, ey;
    axis(d, ex, ey);
    double qu = ou + ex, qv = ov + ey, t_prev = 0.;
    for(int step = 0; step < trace_cap_; ++step) {
      int gp = -1, k = -1;
      const int a = arrive(f, qu, qv, d, gp, k);
      if(a > 0) return dir_begin_[gp] + k;
      if(a < 0) return -1;
      axis(d, ex, ey);
      double side[3], along[3];
      for(int i = 0; i < 3; ++i) {
        const double du = uv(f, i)[0] - ou, dv = uv(f, i)[1] - ov;
        side[i] = ex * dv - ey * du;
        along[i] = ex * du + ey * dv;
      }
      // Safety net against inconsistent transitions: the position along the line where the
      // face is entered (approximate) must not go back nor beyond the target.
      double t = t_prev;
      if(kind == Dir::EDGE) {
        const int a = idx, b = (idx + 1) % 3;
        if(side[a] > 0 && side[b] < 0) t = along[a] + (along[b] - along[a]) * side[a] / (side[a] - side[b]);
      } else if(kind == Dir::VERTEX) {
        t = along[idx];
      }
      if(t < t_prev - 1e-6 || t > 1. + 1e-6) return -1;
      t_prev = std::max(t, t_prev);
      int exit_edge = -1, exit_vertex = -1;
      switch(kind) {
      case Dir::INTERIOR:
        for(int i = 0; i < 3; ++i)
          if(side[i] == 0 && along[i] > 0) exit_vertex = i;
        if(exit_vertex < 0)
          for(int i = 0; i < 3; ++i)
            if(side[i] < 0 && side[(i + 1) % 3] > 0) exit_edge = i;
        break;
      case Dir::EDGE: {
        const int c3 = (idx + 2) % 3;
        if(!(side[idx] > 0 && side[(idx + 1) % 3] < 0)) return -1;
        if(side[c3] == 0) exit_vertex = c3;
        else exit_edge = side[c3] > 0 ? (idx + 1) % 3 : c3;
        break;
      }
      case Dir::VERTEX: {
        const int c1 = (idx + 1) % 3, c2 = (idx + 2) % 3;
        if(side[c1] == 0 && along[c1] > along[idx]) exit_vertex = c1;
        else if(side[c2] == 0 && along[c2] > along[idx]) exit_vertex = c2;
        else if(side[c1] < 0 && side[c2] > 0) exit_edge = c1;
        break;
      }
      default: { // ALONG edge idx
        const int c1 = (idx + 1) % 3;
        if(side[idx] != 0 || side[c1] != 0) return -1;
        exit_vertex = along[c1] > along[idx] ? c1 : idx;
        break;
      }
      }
      if(exit_edge >= 0) {
        if(!usable_neighbor(f, exit_edge)) return -1;
        transform(f, exit_edge, ou, ov);
        transform(f, exit_edge, qu, qv);
        d = (d + rot_[3 * f + exit_edge]) & 3;
        idx = m_.neighbor_edge[f][exit_edge];
        f = m_.neighbor[f][exit_edge];
        kind = Dir::EDGE;
      } else if(exit_vertex >= 0) {
        int c = exit_vertex;
        if(!pass_vertex(f, c, ou, ov, qu, qv, d)) return -1;
        kind = Dir::VERTEX;
        idx = c;
      } else {
        return -1;
      }
    }
    return -1;
  }

  void trace_all()
  {
    const int n = static_cast<int>(dirs_.size());
    arrival_.assign(n, -1);
    for(int h = 0; h < n; ++h) arrival_[h] = trace(dirs_[h]);
    // only traces that are each other's reverse are kept
    std::vector<char> ok(n, 0);
    for(int h = 0; h < n; ++h) ok[h] = arrival_[h] >= 0 && arrival_[arrival_[h]] == h;
    for(int h = 0; h < n; ++h)
      if(!ok[h]) {
        arrival_[h] = -1;
        ++report.failed_traces;
      }
  }

  int degree(int gp) const { return dir_begin_[gp + 1] - dir_begin_[gp]; }

  int next(int h) const
  {
    const int t = arrival_[h];
    if(t < 0) return -1;
    const int b = dir_gp_[t], j = t - dir_begin_[b];
    return dir_begin_[b] + (j - 1 + degree(b)) % degree(b);
  }

  void build_faces()
  {
    const int n = static_cast<int>(dirs_.size());
    std::vector<char> visited(n, 0), used(n, 0);
    std::vector<std::array<int, 4> > quads; // half-edges
    std::unordered_map<std::uint64_t, int> edge_of;
    edge_of.reserve(2 * n);
    auto key = [](int a, int b) {
      return (static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint32_t>(b);
    };
    const int loop_cap = 64;
    std::vector<int> seq;
    for(int h = 0; h < n; ++h) {
      if(visited[h] || arrival_[h] < 0) continue;
      seq.clear();
      int cur = h;
      bool closed = false, outside = false;
      while(true) {
        seq.push_back(cur);
        if(outside_[cur]) { outside = true; break; }
        cur = next(cur);
        if(cur < 0 || visited[cur]) break;
        if(cur == h) { closed = true; break; }
        if(static_cast<int>(seq.size()) > loop_cap) break;
      }
      if(outside) { // a boundary loop (or part of one): not a face
        for(int x : seq) visited[x] = 1;
        continue;
      }
      if(!closed) continue; // handled below
      for(int x : seq) visited[x] = 1;
      bool ok = seq.size() == 4;
      if(ok)
        for(int i = 0; i < 4; ++i)
          for(int j = i + 1; j < 4; ++j)
            if(dir_gp_[seq[i]] == dir_gp_[seq[j]]) ok = false;
      if(ok) // no duplicate oriented edge, and glued only to the partner half-edge
        for(int i = 0; i < 4 && ok; ++i) {
          const int a = dir_gp_[seq[i]], b = dir_gp_[seq[(i + 1) % 4]];
          if(edge_of.count(key(a, b))) ok = false;
          auto it = edge_of.find(key(b, a));
          if(it != edge_of.end() && it->second != arrival_[seq[i]]) ok = false;
        }
      if(!ok) { ++report.dropped_faces; continue; }
      for(int i = 0; i < 4; ++i) {
        edge_of[key(dir_gp_[seq[i]], dir_gp_[seq[(i + 1) % 4]])] = seq[i];
        used[seq[i]] = 1;
      }
      quads.push_back({seq[0], seq[1], seq[2], seq[3]});
    }
    // the open chains left: one dropped face per chain (failed boundary traces are no face)
    for(int h = 0; h < n; ++h)
      if(arrival_[h] < 0 && outside_[h]) visited[h] = 1;
    {
      std::vector<char> has_pred(n, 0);
      for(int h = 0; h < n; ++h)
        if(!visited[h]) {
          const int x = next(h);
          if(x >= 0 && !visited[x]) has_pred[x] = 1;
        }
      for(int pass = 0; pass < 2; ++pass)
        for(int h = 0; h < n; ++h) {
          if(visited[h] || (pass == 0 && has_pred[h])) continue;
          ++report.dropped_faces;
          for(int x = h; x >= 0 && !visited[x]; x = next(x)) visited[x] = 1;
        }
    }
    // one output vertex per fan of written quads around a grid point
    std::vector<int> out_of(n, -1);
    const int ngp = static_cast<int>(gp_kind_.size());
    for(int gp = 0; gp < ngp; ++gp) {
      const int b = dir_begin_[gp], deg = degree(gp);
      int nused = 0, start = -1;
      for(int k = 0; k < deg; ++k)
        if(used[b + k]) {
          ++nused;
          if(!used[b + (k + deg - 1) % deg]) start = k;
        }
      if(nused == 0) continue;
      const int source = gp_kind_[gp] == ON_VERTEX ? gp_ref_[gp] : -1;
      const bool on_boundary = gp_kind_[gp] == ON_VERTEX ? m_.vertex_on_boundary[gp_ref_[gp]] != 0
                               : gp_kind_[gp] == ON_EDGE ? m_.neighbor[gp_ref_[gp] / 3][gp_ref_[gp] % 3] < 0 ||
                                                               on_ear_[gp_ref_[gp]]
                                                          : false;
      if(nused == deg) {
        for(int k = 0; k < deg; ++k) out_of[b + k] = static_cast<int>(out_vertices.size());
        out_vertices.push_back({gp_pos_[gp], source, on_boundary});
        continue;
      }
      for(int s = 0; s < deg; ++s) {
        const int k = (start + s) % deg;
        if(!used[b + k]) continue;
        if(!used[b + (k + deg - 1) % deg]) out_vertices.push_back({gp_pos_[gp], source, on_boundary});
        out_of[b + k] = static_cast<int>(out_vertices.size()) - 1;
      }
    }
    out_quads.reserve(quads.size());
    for(const auto& q : quads)
      out_quads.push_back({out_of[q[0]], out_of[q[1]], out_of[q[2]], out_of[q[3]]});
  }
};

/// The quads without the isolated ones (that share no edge with another quad, when there
/// are several), and the vertices the others use, renumbered in their order.
template <class Vertex>
std::pair<std::vector<Vertex>, std::vector<std::array<int, 4> > >
drop_isolated_quads(const std::vector<Vertex>& vertices, const std::vector<std::array<int, 4> >& quads)
{
  std::map<std::pair<int, int>, int> uses;
  auto key = [](int a, int b) { return std::make_pair((std::min)(a, b), (std::max)(a, b)); };
  for(const auto& q : quads)
    for(int i = 0; i < 4; ++i) ++uses[key(q[i], q[(i + 1) % 4])];
  std::vector<std::array<int, 4> > kept;
  for(const auto& q : quads) {
    bool isolated = quads.size() > 1;
    for(int i = 0; i < 4; ++i) isolated = isolated && uses[key(q[i], q[(i + 1) % 4])] == 1;
    if(!isolated) kept.push_back(q);
  }
  std::vector<int> id(vertices.size(), -1);
  std::vector<char> used(vertices.size(), 0);
  for(const auto& q : kept)
    for(int v : q) used[v] = 1;
  // vertices no quad used before stay (the extraction's own accounting), those of dropped
  // quads go
  std::vector<char> was_used(vertices.size(), 0);
  for(const auto& q : quads)
    for(int v : q) was_used[v] = 1;
  std::vector<Vertex> out;
  for(std::size_t v = 0; v < vertices.size(); ++v)
    if(used[v] || !was_used[v]) {
      id[v] = static_cast<int>(out.size());
      out.push_back(vertices[v]);
    }
  for(auto& q : kept)
    for(int& v : q) v = id[v];
  return {out, kept};
}

/// the vertices of valence other than 4 (3 on the boundary), and those no face uses
template <class PolygonMesh>
int count_irregular_vertices(const PolygonMesh& quads)
{
  int n = 0;
  for(auto v : vertices(quads)) {
    if(halfedge(v, quads) == boost::graph_traits<PolygonMesh>::null_halfedge()) {
      ++n;
      continue;
    }
    const int val = static_cast<int>(degree(v, quads));
    n += CGAL::is_border(v, quads) ? val != 3 : val != 4;
  }
  return n;
}

} // namespace internal

/// \ingroup PkgConsistentCrossFieldsRef
/// Extracts the quad mesh of the integer iso-lines of a seamless integer-grid
/// parametrization `p` of the triangle mesh `m`.
///
/// The algorithm (all decisions are exact: the parameters are dyadic, see
/// `Seamless_parametrization`):
///  1. *Grid points.* The integer points of the parameter domain are found, each once: at the
///     input vertices whose corner parameter is integer, in the interior of edges (an edge is
///     owned by one of its non-flipped faces, orientation test == 0) and strictly inside
///     faces (scan of the integer rows, orientation tests > 0). Faces of non-positive
///     parameter area are *flipped*: they are counted, skipped, and act as holes.
///  2. *Directions.* Every grid point gets its outgoing axis directions in counterclockwise
///     order: the 4 axis directions of the chart inside a face or on an edge (those entering
///     a missing face left out); at an input vertex, the fan of faces is walked
///     counterclockwise and each face contributes the axis directions in its half-open corner
///     sector [edge to the next corner, edge to the previous corner), the last face before
///     the boundary or a flipped face its closed sector, so that a singular vertex of index
///     k/4 gets 4 - k directions and a boundary vertex the directions inside the surface,
///     including those along the boundary. An angular gap between consecutive directions
///     that crosses the boundary (or a flipped face) is marked *outside*.
///  3. *Traces.* From every grid point along every direction the iso-line is walked through
///     the faces for one unit of parameter length. Its origin o and target q = o + e are
///     integer points and are carried exactly from chart to chart by the transitions
///     (x_g = R^r x_f + t, t computed from a shared vertex); inside a chart the line is
///     axis-aligned, so the side of a corner with respect to the line is an exact
///     difference and gives the exit edge, or the exit vertex when the line passes exactly
///     through a vertex or runs along an edge; the walk then continues in the face of the
///     fan whose sector contains the direction. Arrival is detected by exact orientation
///     tests (`Epick`) of q against the edges of the current face, and gives the arrival
///     grid point and the index of the reverse direction there. A trace fails when it meets
///     the boundary or a flipped face, goes back or beyond its target, exceeds a step cap,
///     or does not arrive where the reverse trace starts; failures are counted per direction.
///  4. *Faces.* With counterclockwise directions the half-edge after (a, i) -> (b, j) is
///     (b, (j - 1 + deg_b) % deg_b). Closed loops of 4 half-edges between 4 distinct grid
///     points are quads; loops that use an outside gap are the boundary and are skipped;
///     other loops and open chains are counted as dropped, as are quads that would repeat an
///     oriented edge or glue an edge to a half-edge that is not its partner. Around a grid
///     point the written quads form fans of consecutive gaps; each fan gets its own output
///     vertex, so that the output is a manifold even around holes.
///
/// `quads` is cleared, then receives one vertex per grid point (one per fan of quads if the
/// quads around a grid point do not form a single fan) at its position on the input surface
/// in world coordinates, and one face per quad, oriented as the input. The result is always a
/// valid manifold polygon mesh, possibly with holes where the parametrization is not valid.
/// If `source_vertex` is given, it receives for every output vertex (in the order of
/// creation, which is the vertex index order of a `Surface_mesh`) the input vertex it sits
/// on, or -1.
///
/// \tparam PolygonMesh a model of `MutableFaceGraph` with an internal vertex point map whose
/// point type can be constructed from three doubles, e.g. `CGAL::Surface_mesh<Epick::Point_3>`
/// \param m the triangle mesh (`Cross_field_shape::mesh()`)
/// \param p a seamless integer-grid parametrization of `m` (`integer_grid_parametrization()`)
/// \param quads receives the quad mesh
/// \param source_vertex if not null, receives the input vertex under every output vertex, or -1
///
/// \throws Invalid_input if `p` does not have as many faces as `m`
template <class PolygonMesh>
Quad_extraction_report extract_quad_mesh(const Triangle_mesh_arrays& m,
                                         const Seamless_parametrization& p,
                                         PolygonMesh& quads,
                                         std::vector<int>* source_vertex = nullptr)
{
  typedef boost::graph_traits<PolygonMesh> GT;
  typedef typename GT::vertex_descriptor vertex_descriptor;
  typedef typename boost::property_map<PolygonMesh, CGAL::vertex_point_t>::type VPM;
  typedef typename boost::property_traits<VPM>::value_type Point;

  internal::Quad_extractor x(m, p);
  x.run();
  Quad_extraction_report r = x.report;

  // a quad that shares no edge with another one is a fragment cut off by the failures
  // around it, not a part of the surface: closing the hole around it would make a pillow of
  // two quads on the same four vertices. It is dropped, with its vertices.
  const auto kept = internal::drop_isolated_quads(x.out_vertices, x.out_quads);
  r.dropped_faces += static_cast<int>(x.out_quads.size() - kept.second.size());
  const auto& out_vertices = kept.first;
  const auto& out_quads = kept.second;

  CGAL::clear(quads);
  VPM vpm = get(CGAL::vertex_point, quads);
  std::vector<vertex_descriptor> vd(out_vertices.size());
  for(std::size_t i = 0; i < vd.size(); ++i) {
    vd[i] = add_vertex(quads);
    const Eigen::Vector3d& q = out_vertices[i].position;
    put(vpm, vd[i], Point(q.x(), q.y(), q.z()));
  }
  for(const auto& q : out_quads) {
    const std::array<vertex_descriptor, 4> f = {vd[q[0]], vd[q[1]], vd[q[2]], vd[q[3]]};
    if(CGAL::Euler::add_face(f, quads) == GT::null_face()) {
      ++r.dropped_faces;
      continue;
    }
    ++r.quads;
  }
  // the holes that the failures left, closed with quads where possible
  {
    const auto vim = CGAL::get_initialized_vertex_index_map(quads);
    std::vector<char> on_boundary(vd.size(), 0);
    for(std::size_t i = 0; i < vd.size(); ++i) on_boundary[get(vim, vd[i])] = out_vertices[i].on_boundary;
    const internal::Quad_hole_filling_report fill = internal::fill_quad_mesh_holes(
        quads, [&](vertex_descriptor v) { return on_boundary[get(vim, v)] != 0; });
    r.filled_holes = fill.filled_holes;
    r.hole_quads = fill.added_quads;
    r.open_holes = fill.open_holes;
    r.quads += fill.added_quads;
  }
  r.grid_points = static_cast<int>(vd.size());
  r.irregular_vertices = internal::count_irregular_vertices(quads);
  if(source_vertex) {
    source_vertex->resize(vd.size());
    for(std::size_t i = 0; i < vd.size(); ++i) (*source_vertex)[i] = out_vertices[i].source;
  }
  return r;
}

} // namespace Consistent_cross_fields
} // namespace CGAL

#endif // CGAL_CONSISTENT_CROSS_FIELDS_QUAD_EXTRACTION_H
