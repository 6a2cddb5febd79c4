// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// render_mesh: renders polygon meshes (triangles, quads or any polygons, in any format that
// CGAL::IO::read_polygon_soup() reads: OFF, OBJ, PLY, STL, ...) to a PNG image, without a
// display, so that the quad meshes of the package can be looked at in screenshots.
//
//   render_mesh [options] input.(off|obj) [input2 ...] output.png
//     --width W --height H     image size in pixels (default 1200x900)
//     --view V                 V in x|y|z|-x|-y|-z|iso: the camera sits on that axis and looks
//                              at the mesh (default iso: a 3/4 view from the +x, +y, +z side,
//                              azimuth 35, elevation 25). +y is up, except for the y views (up
//                              is -z for y, +z for -y); for z, +x points right and +y up.
//     --azimuth DEG            camera direction (cos(el) sin(az), sin(el), cos(el) cos(az)),
//     --elevation DEG          that is az = 0, el = 0 is the z view; override --view, a missing
//                              one of the two is 0
//     --edges / --no-edges     draw the polygon edges as dark lines (default on); on dense
//                              meshes the lines are made lighter so that the shape shows
//     --irregular              marks the interior vertices whose valence is not the regular
//                              one with dots: blue for a valence below, red above. The regular
//                              valence is 4, or 6 when most polygons are triangles. A vertex is
//                              interior when each of its edges has exactly two polygons.
//     --title TEXT             a title at the top of the image (upper case, 5x7 pixel font)
//     --no-labels              no file name under each panel (labels are drawn only when
//                              there are several inputs)
//     --ssaa N                 supersampling factor, 1 to 4 (default 2)
//     --face-colors FILE       the colors of the polygons of the next input without colors
//                              yet (the first --face-colors goes to the first input, and so
//                              on): one line per polygon, "r g b" in [0, 1], in the order of
//                              the file; the default is a light blue-gray
//
// Several inputs are laid out side by side, each fitted in its own panel, for comparing the
// two meshes of a pair. The rendering is a z-buffer software rasterizer with orthographic
// projection, flat two-sided Lambert shading with a headlight, and edges drawn with a depth
// test and a small depth bias. The PNG is written with libpng. Exit status 0 on success, 1 on any
// error (unreadable input, bad options, output not writable).

#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Simple_cartesian.h>

#include <png.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <chrono>
#include <cmath>
#include <csetjmp>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

namespace {

typedef CGAL::Simple_cartesian<double> Kernel;
typedef Kernel::Point_3 Point_3;
typedef std::vector<std::size_t> Polygon;

struct Vec3
{
  double x, y, z;
};

inline double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Vec3 cross(const Vec3& a, const Vec3& b)
{
  return Vec3{a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

struct Rgb
{
  std::uint8_t r, g, b;
};

// ---------------------------------------------------------------------------------------
// PNG writer (libpng)
// ---------------------------------------------------------------------------------------

// Writes the RGB image, row by row from the top, as an 8-bit PNG. False if the file cannot
// be opened or libpng reports an error (which it does through longjmp, caught here).
bool write_png(const std::string& filename, int width, int height, const std::vector<Rgb>& pixels)
{
  std::FILE* file = std::fopen(filename.c_str(), "wb");
  if(!file) return false;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  bool ok = png && info;
  if(ok && setjmp(png_jmpbuf(png)) == 0) {
    png_init_io(png, file);
    png_set_IHDR(png, info, png_uint_32(width), png_uint_32(height), 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    static_assert(sizeof(Rgb) == 3, "one pixel is three bytes");
    for(int y = 0; y < height; ++y)
      png_write_row(png, reinterpret_cast<png_const_bytep>(pixels.data() + std::size_t(y) * std::size_t(width)));
    png_write_end(png, nullptr);
  } else {
    ok = false;
  }
  png_destroy_write_struct(png ? &png : nullptr, info ? &info : nullptr);
  return std::fclose(file) == 0 && ok;
}

// ---------------------------------------------------------------------------------------
// A 5x7 pixel font for the title and the labels (upper case, digits, some punctuation).
// ---------------------------------------------------------------------------------------

struct Glyph
{
  char c;
  const char* rows[7];
};

const Glyph glyphs[] = {
  {'A', {".###.", "#...#", "#...#", "#####", "#...#", "#...#", "#...#"}},
  {'B', {"####.", "#...#", "#...#", "####.", "#...#", "#...#", "####."}},
  {'C', {".###.", "#...#", "#....", "#....", "#....", "#...#", ".###."}},
  {'D', {"####.", "#...#", "#...#", "#...#", "#...#", "#...#", "####."}},
  {'E', {"#####", "#....", "#....", "####.", "#....", "#....", "#####"}},
  {'F', {"#####", "#....", "#....", "####.", "#....", "#....", "#...."}},
  {'G', {".###.", "#...#", "#....", "#.###", "#...#", "#...#", ".####"}},
  {'H', {"#...#", "#...#", "#...#", "#####", "#...#", "#...#", "#...#"}},
  {'I', {".###.", "..#..", "..#..", "..#..", "..#..", "..#..", ".###."}},
  {'J', {"..###", "...#.", "...#.", "...#.", "...#.", "#..#.", ".##.."}},
  {'K', {"#...#", "#..#.", "#.#..", "##...", "#.#..", "#..#.", "#...#"}},
  {'L', {"#....", "#....", "#....", "#....", "#....", "#....", "#####"}},
  {'M', {"#...#", "##.##", "#.#.#", "#.#.#", "#...#", "#...#", "#...#"}},
  {'N', {"#...#", "#...#", "##..#", "#.#.#", "#..##", "#...#", "#...#"}},
  {'O', {".###.", "#...#", "#...#", "#...#", "#...#", "#...#", ".###."}},
  {'P', {"####.", "#...#", "#...#", "####.", "#....", "#....", "#...."}},
  {'Q', {".###.", "#...#", "#...#", "#...#", "#.#.#", "#..#.", ".##.#"}},
  {'R', {"####.", "#...#", "#...#", "####.", "#.#..", "#..#.", "#...#"}},
  {'S', {".####", "#....", "#....", ".###.", "....#", "....#", "####."}},
  {'T', {"#####", "..#..", "..#..", "..#..", "..#..", "..#..", "..#.."}},
  {'U', {"#...#", "#...#", "#...#", "#...#", "#...#", "#...#", ".###."}},
  {'V', {"#...#", "#...#", "#...#", "#...#", "#...#", ".#.#.", "..#.."}},
  {'W', {"#...#", "#...#", "#...#", "#.#.#", "#.#.#", "#.#.#", ".#.#."}},
  {'X', {"#...#", "#...#", ".#.#.", "..#..", ".#.#.", "#...#", "#...#"}},
  {'Y', {"#...#", "#...#", ".#.#.", "..#..", "..#..", "..#..", "..#.."}},
  {'Z', {"#####", "....#", "...#.", "..#..", ".#...", "#....", "#####"}},
  {'0', {".###.", "#...#", "#..##", "#.#.#", "##..#", "#...#", ".###."}},
  {'1', {"..#..", ".##..", "..#..", "..#..", "..#..", "..#..", ".###."}},
  {'2', {".###.", "#...#", "....#", "...#.", "..#..", ".#...", "#####"}},
  {'3', {"#####", "...#.", "..#..", "...#.", "....#", "#...#", ".###."}},
  {'4', {"...#.", "..##.", ".#.#.", "#..#.", "#####", "...#.", "...#."}},
  {'5', {"#####", "#....", "####.", "....#", "....#", "#...#", ".###."}},
  {'6', {"..##.", ".#...", "#....", "####.", "#...#", "#...#", ".###."}},
  {'7', {"#####", "....#", "...#.", "..#..", ".#...", ".#...", ".#..."}},
  {'8', {".###.", "#...#", "#...#", ".###.", "#...#", "#...#", ".###."}},
  {'9', {".###.", "#...#", "#...#", ".####", "....#", "...#.", ".##.."}},
  {'.', {".....", ".....", ".....", ".....", ".....", ".##..", ".##.."}},
  {',', {".....", ".....", ".....", ".....", ".##..", "..#..", ".#..."}},
  {'-', {".....", ".....", ".....", "#####", ".....", ".....", "....."}},
  {'_', {".....", ".....", ".....", ".....", ".....", ".....", "#####"}},
  {'/', {".....", "....#", "...#.", "..#..", ".#...", "#....", "....."}},
  {':', {".....", ".##..", ".##..", ".....", ".##..", ".##..", "....."}},
  {'(', {"...#.", "..#..", ".#...", ".#...", ".#...", "..#..", "...#."}},
  {')', {".#...", "..#..", "...#.", "...#.", "...#.", "..#..", ".#..."}},
  {'[', {".###.", ".#...", ".#...", ".#...", ".#...", ".#...", ".###."}},
  {']', {".###.", "...#.", "...#.", "...#.", "...#.", "...#.", ".###."}},
  {'=', {".....", ".....", "#####", ".....", "#####", ".....", "....."}},
  {'+', {".....", "..#..", "..#..", "#####", "..#..", "..#..", "....."}},
  {'%', {"##..#", "##..#", "...#.", "..#..", ".#...", "#..##", "#..##"}},
  {'#', {".#.#.", ".#.#.", "#####", ".#.#.", "#####", ".#.#.", ".#.#."}},
  {'\'', {"..#..", "..#..", ".....", ".....", ".....", ".....", "....."}},
  {'<', {"...#.", "..#..", ".#...", "#....", ".#...", "..#..", "...#."}},
  {'>', {".#...", "..#..", "...#.", "....#", "...#.", "..#..", ".#..."}},
  {'?', {".###.", "#...#", "....#", "...#.", "..#..", ".....", "..#.."}},
};

const Glyph* find_glyph(char c)
{
  if(c >= 'a' && c <= 'z')
    c = char(c - 'a' + 'A');
  for(const Glyph& g : glyphs)
    if(g.c == c)
      return &g;
  return nullptr;
}

// Text width in pixels at `scale` pixels per font pixel (6 font pixels a character).
int text_width(const std::string& text, int scale) { return int(text.size()) * 6 * scale - scale; }

void draw_text(std::vector<Rgb>& image, int width, int height, int x0, int y0,
               const std::string& text, int scale, Rgb color)
{
  for(std::size_t k = 0; k < text.size(); ++k) {
    if(text[k] == ' ')
      continue;
    const Glyph* g = find_glyph(text[k]);
    if(g == nullptr)
      g = find_glyph('?');
    const int gx = x0 + int(k) * 6 * scale;
    for(int r = 0; r < 7; ++r)
      for(int c = 0; c < 5; ++c) {
        if(g->rows[r][c] != '#')
          continue;
        for(int dy = 0; dy < scale; ++dy)
          for(int dx = 0; dx < scale; ++dx) {
            const int x = gx + c * scale + dx, y = y0 + r * scale + dy;
            if(x >= 0 && x < width && y >= 0 && y < height)
              image[std::size_t(y) * width + x] = color;
          }
      }
  }
}

// ---------------------------------------------------------------------------------------
// Rasterizer
// ---------------------------------------------------------------------------------------

struct Camera
{
  Vec3 right, up, back; // `back` points from the scene toward the camera
};

Camera make_camera(double azimuth_deg, double elevation_deg)
{
  const double pi = 3.14159265358979323846;
  const double az = azimuth_deg * pi / 180., el = elevation_deg * pi / 180.;
  Camera cam;
  cam.back = Vec3{std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az)};
  cam.up = Vec3{-std::sin(el) * std::sin(az), std::cos(el), -std::sin(el) * std::cos(az)};
  cam.right = cross(cam.up, cam.back);
  return cam;
}

struct Mesh
{
  std::string filename;
  std::vector<Point_3> points;
  std::vector<Polygon> polygons;
  std::vector<std::array<double, 3> > colors; // one per polygon, or empty: the default
};

// The supersampled frame: colors, depths (larger is nearer) and the edge coverage.
struct Frame
{
  int width = 0, height = 0;
  std::vector<Rgb> color;
  std::vector<float> depth;
  std::vector<std::uint8_t> edge;
};

struct Dot
{
  double x, y;   // in output pixels
  double radius; // in output pixels
  bool above;    // valence above the regular one
};

struct Screen_point
{
  double x, y, z;
};

void raster_triangle(Frame& f, const Screen_point& a, const Screen_point& b,
                     const Screen_point& c, Rgb color, int clip_x0, int clip_x1, int clip_y0,
                     int clip_y1)
{
  const double area = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
  if(!(std::abs(area) > 1e-12))
    return;
  const int x0 = std::max(clip_x0, int(std::floor(std::min({a.x, b.x, c.x}))));
  const int x1 = std::min(clip_x1 - 1, int(std::ceil(std::max({a.x, b.x, c.x}))));
  const int y0 = std::max(clip_y0, int(std::floor(std::min({a.y, b.y, c.y}))));
  const int y1 = std::min(clip_y1 - 1, int(std::ceil(std::max({a.y, b.y, c.y}))));
  if(x0 > x1 || y0 > y1)
    return;
  const double inv = 1. / area;
  // Normalized edge functions: w_a + w_b + w_c = 1 inside, each one linear in (x, y).
  auto edge_fn = [&](const Screen_point& p, const Screen_point& q, double& cx, double& cy,
                     double& c0) {
    cx = -(q.y - p.y) * inv;
    cy = (q.x - p.x) * inv;
    c0 = ((q.y - p.y) * p.x - (q.x - p.x) * p.y) * inv;
  };
  double ax, ay, a0, bx, by, b0, cx, cy, c0;
  edge_fn(b, c, ax, ay, a0); // weight of a
  edge_fn(c, a, bx, by, b0); // weight of b
  edge_fn(a, b, cx, cy, c0); // weight of c
  const double eps = -1e-9;
  for(int y = y0; y <= y1; ++y) {
    const double py = y + 0.5, px = x0 + 0.5;
    double wa = ax * px + ay * py + a0, wb = bx * px + by * py + b0, wc = cx * px + cy * py + c0;
    std::size_t idx = std::size_t(y) * f.width + x0;
    for(int x = x0; x <= x1; ++x, ++idx, wa += ax, wb += bx, wc += cx) {
      if(wa < eps || wb < eps || wc < eps)
        continue;
      const float z = float(wa * a.z + wb * b.z + wc * c.z);
      if(z > f.depth[idx]) {
        f.depth[idx] = z;
        f.color[idx] = color;
      }
    }
  }
}

// Marks the edge coverage along the segment pq, `thickness` pixels wide, where it is not
// behind the surface by more than `bias`.
void raster_edge(Frame& f, const Screen_point& p, const Screen_point& q, int thickness,
                 double bias, std::uint8_t alpha, int clip_x0, int clip_x1, int clip_y0,
                 int clip_y1)
{
  const double dx = q.x - p.x, dy = q.y - p.y, dz = q.z - p.z;
  const int steps = std::max(1, int(std::ceil(std::max(std::abs(dx), std::abs(dy)))));
  const double half = 0.5 * thickness;
  for(int s = 0; s <= steps; ++s) {
    const double t = double(s) / steps;
    const double x = p.x + t * dx, y = p.y + t * dy, z = p.z + t * dz;
    const int ix0 = int(std::lround(x - half)), iy0 = int(std::lround(y - half));
    for(int iy = std::max(iy0, clip_y0); iy < std::min(iy0 + thickness, clip_y1); ++iy)
      for(int ix = std::max(ix0, clip_x0); ix < std::min(ix0 + thickness, clip_x1); ++ix) {
        const std::size_t idx = std::size_t(iy) * f.width + ix;
        if(z + bias >= f.depth[idx] && f.edge[idx] < alpha)
          f.edge[idx] = alpha;
      }
  }
}

struct Render_stats
{
  std::size_t faces = 0, triangles = 0, irregular_below = 0, irregular_above = 0;
};

// Renders one mesh into the panel [px0, px1) x [py0, py1) of the supersampled frame.
void render_panel(Frame& f, const Mesh& mesh, const Camera& cam, int px0, int px1, int py0,
                  int py1, int ss, bool draw_edges, bool mark_irregular, std::vector<Dot>& dots,
                  Render_stats& stats)
{
  const std::size_t nv = mesh.points.size();
  std::vector<char> used(nv, 0);
  for(const Polygon& poly : mesh.polygons)
    for(std::size_t v : poly)
      used[v] = 1;

  // Projection, then the fit of the used points into the panel with a margin.
  std::vector<Screen_point> sp(nv);
  double xmin = std::numeric_limits<double>::max(), xmax = -xmin, ymin = xmin, ymax = -xmin;
  double zsum = 0;
  std::size_t nused = 0;
  for(std::size_t i = 0; i < nv; ++i) {
    const Vec3 p{mesh.points[i].x(), mesh.points[i].y(), mesh.points[i].z()};
    sp[i] = Screen_point{dot(p, cam.right), dot(p, cam.up), dot(p, cam.back)};
    if(!used[i])
      continue;
    xmin = std::min(xmin, sp[i].x);
    xmax = std::max(xmax, sp[i].x);
    ymin = std::min(ymin, sp[i].y);
    ymax = std::max(ymax, sp[i].y);
    zsum += sp[i].z;
    ++nused;
  }
  if(nused == 0)
    return;
  const double zmean = zsum / double(nused);
  const double pw = px1 - px0, ph = py1 - py0;
  const double margin = 0.05 * std::min(pw, ph);
  const double ext_x = xmax - xmin, ext_y = ymax - ymin;
  double scale = std::numeric_limits<double>::max();
  if(ext_x > 0)
    scale = std::min(scale, (pw - 2 * margin) / ext_x);
  if(ext_y > 0)
    scale = std::min(scale, (ph - 2 * margin) / ext_y);
  if(scale == std::numeric_limits<double>::max())
    scale = 1;
  const double cx = 0.5 * (px0 + px1), cy = 0.5 * (py0 + py1);
  const double mx = 0.5 * (xmin + xmax), my = 0.5 * (ymin + ymax);
  for(std::size_t i = 0; i < nv; ++i) {
    sp[i].x = cx + (sp[i].x - mx) * scale;
    sp[i].y = cy - (sp[i].y - my) * scale; // image rows go down
    sp[i].z = (sp[i].z - zmean) * scale;   // depth in pixels too
  }

  // Faces: flat two-sided Lambert shading with a headlight and some ambient light.
  const double ambient = 0.22;
  const std::array<double, 3> gray{{0.74, 0.80, 0.90}};
  for(std::size_t p = 0; p < mesh.polygons.size(); ++p) {
    const Polygon& poly = mesh.polygons[p];
    if(poly.size() < 3)
      continue;
    const std::array<double, 3>& base = mesh.colors.empty() ? gray : mesh.colors[p];
    ++stats.faces;
    Vec3 n{0, 0, 0}; // Newell's normal
    for(std::size_t k = 0; k < poly.size(); ++k) {
      const Point_3& p = mesh.points[poly[k]];
      const Point_3& q = mesh.points[poly[(k + 1) % poly.size()]];
      n.x += (p.y() - q.y()) * (p.z() + q.z());
      n.y += (p.z() - q.z()) * (p.x() + q.x());
      n.z += (p.x() - q.x()) * (p.y() + q.y());
    }
    const double len = std::sqrt(dot(n, n));
    const double diffuse = len > 0 ? std::abs(dot(n, cam.back)) / len : 0.;
    const double light = ambient + (1. - ambient) * diffuse;
    const Rgb color{std::uint8_t(std::lround(255. * base[0] * light)),
                    std::uint8_t(std::lround(255. * base[1] * light)),
                    std::uint8_t(std::lround(255. * base[2] * light))};
    for(std::size_t k = 1; k + 1 < poly.size(); ++k) {
      raster_triangle(f, sp[poly[0]], sp[poly[k]], sp[poly[k + 1]], color, px0, px1, py0, py1);
      ++stats.triangles;
    }
  }

  if(!draw_edges && !mark_irregular)
    return;

  // The edges, each once, with the number of polygons on them.
  std::vector<std::uint64_t> keys;
  for(const Polygon& poly : mesh.polygons) {
    if(poly.size() < 3)
      continue;
    for(std::size_t k = 0; k < poly.size(); ++k) {
      std::uint64_t a = poly[k], b = poly[(k + 1) % poly.size()];
      if(a == b)
        continue;
      if(a > b)
        std::swap(a, b);
      keys.push_back((a << 32) | b);
    }
  }
  std::sort(keys.begin(), keys.end());
  std::vector<std::pair<std::uint64_t, int>> edges; // key, number of polygons
  for(std::size_t k = 0; k < keys.size();) {
    std::size_t l = k;
    while(l < keys.size() && keys[l] == keys[k])
      ++l;
    edges.emplace_back(keys[k], int(l - k));
    k = l;
  }
  if(edges.empty())
    return;

  // Median projected edge length in output pixels: the lines are lighter on dense meshes.
  std::vector<double> lengths;
  lengths.reserve(edges.size());
  for(const auto& e : edges) {
    const Screen_point &p = sp[e.first >> 32], &q = sp[e.first & 0xFFFFFFFFu];
    lengths.push_back(std::hypot(p.x - q.x, p.y - q.y) / ss);
  }
  std::nth_element(lengths.begin(), lengths.begin() + lengths.size() / 2, lengths.end());
  const double median = lengths[lengths.size() / 2];

  if(draw_edges) {
    const double opacity = std::clamp((median - 1.) / 5., 0.25, 1.);
    const std::uint8_t alpha = std::uint8_t(std::lround(255. * opacity));
    const double bias = 2.5 * ss; // in pixels of depth
    for(const auto& e : edges)
      raster_edge(f, sp[e.first >> 32], sp[e.first & 0xFFFFFFFFu], ss, bias, alpha, px0, px1,
                  py0, py1);
  }

  if(mark_irregular) {
    std::size_t triangles = 0, others = 0;
    for(const Polygon& poly : mesh.polygons)
      (poly.size() == 3 ? triangles : others) += 1;
    const int regular = triangles > others ? 6 : 4;
    std::vector<int> valence(nv, 0);
    std::vector<char> boundary(nv, 0);
    for(const auto& e : edges) {
      const std::size_t a = e.first >> 32, b = e.first & 0xFFFFFFFFu;
      ++valence[a];
      ++valence[b];
      if(e.second != 2)
        boundary[a] = boundary[b] = 1;
    }
    const double bias = 4. * ss;
    // The dots are smaller on dense meshes, so that neighboring ones stay apart.
    const double dot_radius = std::clamp(0.3 * median, 2., std::max(2., f.height / ss / 160.));
    for(std::size_t i = 0; i < nv; ++i) {
      if(!used[i] || boundary[i] || valence[i] == regular || valence[i] == 0)
        continue;
      (valence[i] < regular ? stats.irregular_below : stats.irregular_above) += 1;
      // Visible when the surface at its pixel (or a neighbor) is not in front of it.
      const int ix = int(std::floor(sp[i].x)), iy = int(std::floor(sp[i].y));
      bool visible = false;
      for(int y = iy - 1; y <= iy + 1 && !visible; ++y)
        for(int x = ix - 1; x <= ix + 1 && !visible; ++x) {
          if(x < px0 || x >= px1 || y < py0 || y >= py1)
            continue;
          if(sp[i].z + bias >= f.depth[std::size_t(y) * f.width + x])
            visible = true;
        }
      if(visible)
        dots.push_back(Dot{sp[i].x / ss, sp[i].y / ss, dot_radius, valence[i] > regular});
    }
  }
}

void draw_dot(std::vector<Rgb>& image, int width, int height, const Dot& d)
{
  const double radius = d.radius;
  const Rgb fill = d.above ? Rgb{225, 30, 30} : Rgb{30, 80, 230};
  const Rgb ring{20, 20, 20};
  const int x0 = int(std::floor(d.x - radius - 1)), x1 = int(std::ceil(d.x + radius + 1));
  const int y0 = int(std::floor(d.y - radius - 1)), y1 = int(std::ceil(d.y + radius + 1));
  for(int y = std::max(0, y0); y <= std::min(height - 1, y1); ++y)
    for(int x = std::max(0, x0); x <= std::min(width - 1, x1); ++x) {
      const double dist = std::hypot(x + 0.5 - d.x, y + 0.5 - d.y);
      const double coverage = std::clamp(radius + 0.5 - dist, 0., 1.);
      if(coverage <= 0)
        continue;
      const double ring_width = std::min(1.2, 0.4 * radius);
      const double t = std::clamp(dist - (radius - ring_width - 0.5), 0., 1.); // 1 on the ring
      Rgb& px = image[std::size_t(y) * width + x];
      auto mix = [&](std::uint8_t bg, std::uint8_t fg, std::uint8_t rg) {
        const double c = fg * (1 - t) + rg * t;
        return std::uint8_t(std::lround(bg * (1 - coverage) + c * coverage));
      };
      px = Rgb{mix(px.r, fill.r, ring.r), mix(px.g, fill.g, ring.g), mix(px.b, fill.b, ring.b)};
    }
}

std::string base_name(const std::string& path)
{
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

bool ends_with_png(const std::string& s)
{
  if(s.size() < 4)
    return false;
  std::string ext = s.substr(s.size() - 4);
  for(char& c : ext)
    c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".png";
}

void print_usage(std::ostream& os)
{
  os << "usage: render_mesh [options] input.(off|obj) [input2 ...] output.png\n"
        "  --width W --height H      image size (default 1200x900)\n"
        "  --view x|y|z|-x|-y|-z|iso camera on that axis, looking at the mesh (default iso)\n"
        "  --azimuth DEG --elevation DEG  camera direction instead of --view (y is up)\n"
        "  --edges / --no-edges      draw polygon edges (default on)\n"
        "  --irregular               mark irregular interior vertices: blue valence < 4,\n"
        "                            red > 4 (6 instead of 4 on triangle meshes)\n"
        "  --title TEXT              title at the top of the image\n"
        "  --no-labels               no file names under the panels\n"
        "  --ssaa N                  supersampling factor 1..4 (default 2)\n"
        "  --face-colors FILE        colors of the next input's polygons: \"r g b\" in [0, 1],\n"
        "                            one line per polygon (one option per input, in order)\n";
}

bool parse_int(const std::string& s, int lo, int hi, int& out)
{
  char* end = nullptr;
  const long v = std::strtol(s.c_str(), &end, 10);
  if(end == s.c_str() || *end != '\0' || v < lo || v > hi)
    return false;
  out = int(v);
  return true;
}

bool parse_double(const std::string& s, double& out)
{
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if(end == s.c_str() || *end != '\0' || !std::isfinite(v))
    return false;
  out = v;
  return true;
}

// Reads one color per polygon ("r g b" in [0, 1], one line each); says what is wrong.
bool read_colors(const std::string& file, std::size_t polygons, std::vector<std::array<double, 3> >& colors)
{
  std::ifstream in(file);
  if(!in) {
    std::cerr << "render_mesh: cannot read the colors '" << file << "'\n";
    return false;
  }
  std::string line;
  std::size_t number = 0;
  while(std::getline(in, line)) {
    ++number;
    if(line.find_first_not_of(" \t\r") == std::string::npos)
      continue;
    std::array<double, 3> c;
    char* at = &line[0];
    for(double& x : c) {
      char* end = nullptr;
      x = std::strtod(at, &end);
      if(end == at || !(x >= 0. && x <= 1.)) {
        std::cerr << "render_mesh: " << file << ":" << number << ": expected three numbers in [0, 1]\n";
        return false;
      }
      at = end;
    }
    colors.push_back(c);
  }
  if(colors.size() != polygons) {
    std::cerr << "render_mesh: " << file << " has " << colors.size() << " colors for " << polygons << " polygons\n";
    return false;
  }
  return true;
}

} // namespace

int main(int argc, char** argv)
{
  typedef std::chrono::steady_clock Clock;
  const auto seconds = [](Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double>(b - a).count();
  };

  const double iso_azimuth = 35., iso_elevation = 25.;
  int width = 1200, height = 900, ss = 2;
  double azimuth = iso_azimuth, elevation = iso_elevation;
  bool have_angles = false;
  double opt_azimuth = 0., opt_elevation = 0.;
  bool draw_edges = true, mark_irregular = false, labels = true;
  std::string title;
  std::vector<std::string> positional, color_files;

  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](std::string& out) {
      if(i + 1 >= argc) {
        std::cerr << "render_mesh: option " << a << " needs a value\n";
        return false;
      }
      out = argv[++i];
      return true;
    };
    std::string v;
    if(a == "-h" || a == "--help") {
      print_usage(std::cout);
      return 0;
    } else if(a == "--width" || a == "--height" || a == "--ssaa") {
      if(!value(v))
        return 1;
      int* target = a == "--width" ? &width : a == "--height" ? &height : &ss;
      const int hi = a == "--ssaa" ? 4 : 16384;
      const int lo = a == "--ssaa" ? 1 : 16;
      if(!parse_int(v, lo, hi, *target)) {
        std::cerr << "render_mesh: bad value for " << a << ": '" << v << "' (an integer in ["
                  << lo << ", " << hi << "])\n";
        return 1;
      }
    } else if(a == "--view") {
      if(!value(v))
        return 1;
      if(v == "x") { azimuth = 90; elevation = 0; }
      else if(v == "-x") { azimuth = -90; elevation = 0; }
      else if(v == "y") { azimuth = 0; elevation = 90; }
      else if(v == "-y") { azimuth = 0; elevation = -90; }
      else if(v == "z") { azimuth = 0; elevation = 0; }
      else if(v == "-z") { azimuth = 180; elevation = 0; }
      else if(v == "iso") { azimuth = iso_azimuth; elevation = iso_elevation; }
      else {
        std::cerr << "render_mesh: bad view '" << v << "' (x, y, z, -x, -y, -z or iso)\n";
        return 1;
      }
    } else if(a == "--azimuth" || a == "--elevation") {
      if(!value(v))
        return 1;
      if(!parse_double(v, a == "--azimuth" ? opt_azimuth : opt_elevation)) {
        std::cerr << "render_mesh: bad value for " << a << ": '" << v << "'\n";
        return 1;
      }
      have_angles = true;
    } else if(a == "--edges") {
      draw_edges = true;
    } else if(a == "--no-edges") {
      draw_edges = false;
    } else if(a == "--irregular") {
      mark_irregular = true;
    } else if(a == "--no-labels") {
      labels = false;
    } else if(a == "--title") {
      if(!value(title))
        return 1;
    } else if(a == "--face-colors") {
      if(!value(v))
        return 1;
      color_files.push_back(v);
    } else if(a.size() > 1 && a[0] == '-' && a[1] == '-') {
      std::cerr << "render_mesh: unknown option " << a << "\n";
      print_usage(std::cerr);
      return 1;
    } else {
      positional.push_back(a);
    }
  }
  if(have_angles) {
    azimuth = opt_azimuth;
    elevation = opt_elevation;
  }
  if(positional.size() < 2) {
    print_usage(std::cerr);
    return 1;
  }
  const std::string output = positional.back();
  positional.pop_back();
  if(!ends_with_png(output)) {
    std::cerr << "render_mesh: the last argument must be the output .png file, got '" << output
              << "'\n";
    return 1;
  }

  // Reading.
  const auto t0 = Clock::now();
  std::vector<Mesh> meshes(positional.size());
  for(std::size_t m = 0; m < positional.size(); ++m) {
    Mesh& mesh = meshes[m];
    mesh.filename = positional[m];
    bool ok = false;
    try {
      ok = CGAL::IO::read_polygon_soup(mesh.filename, mesh.points, mesh.polygons);
    } catch(const std::exception&) {
      ok = false;
    }
    if(!ok || mesh.points.empty() || mesh.polygons.empty()) {
      std::cerr << "render_mesh: cannot read a polygon mesh from '" << mesh.filename << "'\n";
      return 1;
    }
    for(const Polygon& poly : mesh.polygons)
      for(std::size_t v : poly)
        if(v >= mesh.points.size() || v > 0xFFFFFFFFu) {
          std::cerr << "render_mesh: '" << mesh.filename << "' has a polygon with vertex index "
                    << v << " out of range\n";
          return 1;
        }
  }
  if(color_files.size() > meshes.size()) {
    std::cerr << "render_mesh: " << color_files.size() << " --face-colors for " << meshes.size() << " input(s)\n";
    return 1;
  }
  for(std::size_t m = 0; m < color_files.size(); ++m)
    if(!read_colors(color_files[m], meshes[m].polygons.size(), meshes[m].colors))
      return 1;
  const auto t1 = Clock::now();

  // Layout: a title band, the panels side by side, a label band.
  const int title_scale = std::max(2, height / 300), label_scale = std::max(2, height / 450);
  const bool draw_labels = labels && meshes.size() > 1;
  const int title_band = title.empty() ? 0 : 7 * title_scale + 4 * title_scale + 8;
  const int label_band = draw_labels ? 7 * label_scale + 4 * label_scale + 6 : 0;
  if(title_band + label_band + 16 > height) {
    std::cerr << "render_mesh: the image is too small for the title and the labels\n";
    return 1;
  }

  Frame f;
  f.width = width * ss;
  f.height = height * ss;
  const std::size_t npix = std::size_t(f.width) * f.height;
  f.color.assign(npix, Rgb{255, 255, 255});
  f.depth.assign(npix, -std::numeric_limits<float>::infinity());
  f.edge.assign(npix, 0);

  const Camera cam = make_camera(azimuth, elevation);
  std::vector<Dot> dots;
  Render_stats stats;
  const int n = int(meshes.size());
  for(int m = 0; m < n; ++m) {
    const int x0 = int(std::lround(double(width) * m / n)) * ss;
    const int x1 = int(std::lround(double(width) * (m + 1) / n)) * ss;
    render_panel(f, meshes[m], cam, x0, x1, title_band * ss, (height - label_band) * ss, ss,
                 draw_edges, mark_irregular, dots, stats);
  }

  // Edge compositing and the box downsampling.
  const Rgb edge_color{35, 40, 55};
  std::vector<Rgb> image(std::size_t(width) * height);
  const int ss2 = ss * ss;
  for(int y = 0; y < height; ++y)
    for(int x = 0; x < width; ++x) {
      int r = 0, g = 0, b = 0;
      for(int dy = 0; dy < ss; ++dy)
        for(int dx = 0; dx < ss; ++dx) {
          const std::size_t idx = std::size_t(y * ss + dy) * f.width + (x * ss + dx);
          const int e = f.edge[idx];
          const Rgb c = f.color[idx];
          r += (c.r * (255 - e) + edge_color.r * e + 127) / 255;
          g += (c.g * (255 - e) + edge_color.g * e + 127) / 255;
          b += (c.b * (255 - e) + edge_color.b * e + 127) / 255;
        }
      image[std::size_t(y) * width + x] = Rgb{std::uint8_t((r + ss2 / 2) / ss2),
                                              std::uint8_t((g + ss2 / 2) / ss2),
                                              std::uint8_t((b + ss2 / 2) / ss2)};
    }

  // Irregular vertices, panel separators, title and labels, at the output resolution.
  for(const Dot& d : dots)
    draw_dot(image, width, height, d);
  for(int m = 1; m < n; ++m) {
    const int x = int(std::lround(double(width) * m / n));
    for(int y = 0; y < height; ++y)
      image[std::size_t(y) * width + x] = Rgb{200, 200, 205};
  }
  const Rgb text_color{30, 30, 40};
  if(!title.empty())
    draw_text(image, width, height, (width - text_width(title, title_scale)) / 2,
              (title_band - 7 * title_scale) / 2, title, title_scale, text_color);
  if(draw_labels)
    for(int m = 0; m < n; ++m) {
      const std::string label = base_name(meshes[m].filename);
      const int x0 = int(std::lround(double(width) * m / n));
      const int x1 = int(std::lround(double(width) * (m + 1) / n));
      draw_text(image, width, height,
                std::max(x0 + 4, (x0 + x1 - text_width(label, label_scale)) / 2),
                height - label_band + (label_band - 7 * label_scale) / 2, label, label_scale,
                text_color);
    }
  const auto t2 = Clock::now();

  if(!write_png(output, width, height, image)) {
    std::cerr << "render_mesh: cannot write '" << output << "'\n";
    return 1;
  }
  const auto t3 = Clock::now();

  std::cout << "render_mesh: wrote " << output << " (" << width << "x" << height << ", "
            << meshes.size() << " mesh" << (meshes.size() > 1 ? "es" : "") << ", "
            << stats.faces << " faces";
  if(mark_irregular)
    std::cout << ", irregular vertices: " << stats.irregular_below << " below, "
              << stats.irregular_above << " above";
  std::cout << "); read " << seconds(t0, t1) << " s, render " << seconds(t1, t2)
            << " s, write " << seconds(t2, t3) << " s\n";
  return 0;
}
