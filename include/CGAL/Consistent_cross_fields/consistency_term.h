// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_CONSISTENT_CROSS_FIELDS_CONSISTENCY_TERM_H
#define CGAL_CONSISTENT_CROSS_FIELDS_CONSISTENCY_TERM_H

#include <CGAL/Consistent_cross_fields/energy_terms.h>
#include <CGAL/Consistent_cross_fields/internal/Parallel_for.h>

#include <Eigen/Core>
#include <Eigen/Sparse>

#include <algorithm>
#include <cmath>
#include <array>
#include <functional>
#include <vector>

namespace CGAL {
namespace Consistent_cross_fields {

/// \ingroup PkgConsistentCrossFieldsRef
/// What the consistency term needs to know of one shape: its arrays, frames, face-to-vertex
/// interpolation and lumped vertex mass.
struct Consistency_shape
{
  const Triangle_mesh_arrays* mesh; ///< the mesh scaled to unit area (`Cross_field_shape::mesh()`)
  const Face_frames* frames;                  ///< its face frames
  const Sparse_matrix* interpolation; ///< \f$ I_V^F \f$
  const Eigen::VectorXd* mass;        ///< lumped vertex mass
  int offset;                         ///< index of this shape's first unknown in y
};

namespace internal {

typedef Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> Row_major_matrix;

/// The weighted power gradients \f$ q_i = c_i (\nabla f_i)_p \f$ of the columns of
/// `functions` (vertex values) in every face, split by component: `even(f, i)` and
/// `odd(f, i)` are the real and imaginary parts. Returns \f$ \sum_i \sum_f A_f |q_{i,f}|^2 \f$.
inline double power_gradients(const Triangle_mesh_arrays& mesh, const Face_frames& frames,
                              const Eigen::MatrixXd& functions, const Eigen::VectorXd& weights,
                              Row_major_matrix& even, Row_major_matrix& odd)
{
  const int nf = mesh.number_of_faces(), m = static_cast<int>(functions.cols());
  const std::vector<std::array<Complex, 3> > w = gradient_coefficients(mesh, frames);
  const Row_major_matrix F = functions; // the values of one vertex together
  even.resize(nf, m);
  odd.resize(nf, m);
  double norm = 0.;
  for(int f = 0; f < nf; ++f) {
    const double* a = F.data() + std::size_t(mesh.faces[f][0]) * m;
    const double* b = F.data() + std::size_t(mesh.faces[f][1]) * m;
    const double* c = F.data() + std::size_t(mesh.faces[f][2]) * m;
    double n = 0.;
    for(int i = 0; i < m; ++i) {
      const Complex p = weights(i) * power_vector(a[i] * w[f][0] + b[i] * w[f][1] + c[i] * w[f][2]);
      even(f, i) = p.real();
      odd(f, i) = p.imag();
      n += std::norm(p);
    }
    norm += frames.area(f) * n;
  }
  return norm;
}

} // namespace internal

/// \ingroup PkgConsistentCrossFieldsRef
/// What the solver needs of a consistency term, in the full or a reduced basis: products
/// with its Hessian H (never formed), the isotropic part of H's diagonal blocks (for the
/// preconditioner), the faces it couples (for the block structure) and its energy.
/// Unknowns are indexed globally: 2 reals per face, each shape's faces from its `offset`.
class Consistency_term
{
public:
  virtual ~Consistency_term() = default;
  /// out += gamma H y
  virtual void apply(double gamma, const Eigen::VectorXd& y, Eigen::VectorXd& out) const = 0;
  /// d(face) += gamma times half the trace of H's 2x2 diagonal block of the face
  virtual void add_isotropic_diagonal(double gamma, Eigen::VectorXd& d) const = 0;
  /// calls f(a, b) for pairs of global face indices that H couples, enough to connect them
  virtual void for_each_coupling(const std::function<void(int, int)>& f) const = 0;
  /// \f$ E(y) = \frac12 y^T H y \f$
  virtual double energy(const Eigen::VectorXd& y) const = 0;
  /// m, the number of test functions of the term
  virtual int number_of_test_functions() const = 0;
  /// \f$ \nu \f$
  virtual double normalization() const = 0;
  /// True if `for_each_residual_block()` writes the term as a sum of squares of sparse rows
  /// (the full basis); false if its rows are dense in the faces (a reduced basis).
  virtual bool has_sparse_residuals() const { return false; }
  /// Writes gamma E as \f$ \frac12 \sum_b \|W_b\, y_{F_b}\|^2 \f$: calls `f(F_b, W_b)` for
  /// every block b, with \f$ F_b \f$ distinct global face indices and \f$ W_b \f$ a matrix
  /// of 2 |F_b| columns (the two reals of each face of \f$ F_b \f$ in turn). Only terms with
  /// sparse residuals implement it (the sparse least squares of the unit-length variant).
  virtual void for_each_residual_block(double gamma,
                                       const std::function<void(const std::vector<int>&, const Eigen::MatrixXd&)>& f) const
  {
    (void)gamma;
    (void)f;
  }
  /// The threads the products with H may use: `threads` if positive, 0 for the hardware's
  /// (the default). The products of the full basis give the same result whatever the count.
  void set_threads(int threads) { m_threads = threads; }
  /// see `set_threads()`
  int threads() const { return m_threads; }

protected:
  int m_threads = 0; ///< see `set_threads()`
};

/// \ingroup PkgConsistentCrossFieldsRef
/// One consistency term in the full (hat) basis, from a source shape s to a target shape t
/// (the same shape for a symmetry):
/// \f[ E = \frac{\nu}{2} \sum_i \| C \tilde D_s(f_i)\, y_s - \tilde D_t(C f_i)\, y_t \|^2_{M_t} \f]
/// with C the pull-back matrix taking functions on s to functions on t, \f$ f_i \f$ the test
/// functions on s with weights \f$ c_i \f$ (applied to the power gradients), and
/// \f$ \nu = \sigma/\sum_i c_i^2 \|\nabla f_i\|^2 \f$: the term is of order \f$ \sigma \f$
/// for a unit field whatever the number and the weights of the test functions. The design
/// takes for the strength \f$ \sigma \f$ the largest eigenvalue of the test functions:
/// inconsistency is then penalized like a field varying at the frequency of the test
/// functions is by the smoothness energy, on every shape and at every sampling.
///
/// The norm is the \f$ M_t \f$ norm (SPEC 3 leaves the norm open): it makes the energy
/// independent of the sampling and is the limit of the reduced-basis energy
/// \f$ \|B^+ x\|^2 \f$ as the basis grows to the whole space.
///
/// Writing \f$ h_s = \langle y_s, q_i \rangle \f$ per face (\f$ q_i = c_i (\nabla f_i)_p \f$)
/// and \f$ h_t = \langle y_t, q'_i \rangle \f$ (\f$ q'_i = c_i (\nabla C f_i)_p \f$), every term
/// is \f$ \|A [h_s; h_t]\|^2_M \f$ with the fixed sparse \f$ A = [C I_s, -I_t] \f$. So the
/// Hessian is \f$ \sum_i Q_i^T K Q_i \f$, \f$ K = A^T M A \f$: its sparsity is that of K
/// whatever the number of test functions, and it is assembled in one pass over K.
class Full_basis_consistency_term : public Consistency_term
{
public:
  /// Builds the term and its sparse factors.
  /// \param source the shape the test functions live on (\f$ |V_s| \f$ vertices)
  /// \param target the shape they are mapped to (the same shape for a self-map)
  /// \param C the pull-back matrix (\f$ |V_t| \times |V_s| \f$, `pull_back_matrix()` of the map
  ///        from the target to the source)
  /// \param test_functions the test functions \f$ f_i \f$, one per column (\f$ |V_s| \times m \f$)
  /// \param weights their weights \f$ c_i \f$ (m values; the design uses \f$ 1/\lambda_i \f$)
  /// \param strength \f$ \sigma \f$ in the normalization \f$ \nu \f$
  Full_basis_consistency_term(const Consistency_shape& source, const Consistency_shape& target,
                              const Sparse_matrix& C, const Eigen::MatrixXd& test_functions,
                              const Eigen::VectorXd& weights, double strength = 1.)
      : m_source(source), m_target(target)
  {
    const int nfs = source.mesh->number_of_faces(), nft = target.mesh->number_of_faces();
    const double norm =
        internal::power_gradients(*source.mesh, *source.frames, test_functions, weights, m_Qs_even, m_Qs_odd);
    internal::power_gradients(*target.mesh, *target.frames, C * test_functions, weights, m_Qt_even, m_Qt_odd);
    m_nu = norm > 0. ? strength / norm : 0.;
    // A = [C I_s, -I_t]  (|V_t| x (|F_s| + |F_t|))
    const Sparse_matrix CI = C * (*source.interpolation);
    std::vector<Eigen::Triplet<double> > t;
    t.reserve(CI.nonZeros() + target.interpolation->nonZeros());
    for(int k = 0; k < CI.outerSize(); ++k)
      for(Sparse_matrix::InnerIterator it(CI, k); it; ++it) t.emplace_back(it.row(), it.col(), it.value());
    for(int k = 0; k < target.interpolation->outerSize(); ++k)
      for(Sparse_matrix::InnerIterator it(*target.interpolation, k); it; ++it)
        t.emplace_back(it.row(), nfs + it.col(), -it.value());
    m_A.resize(target.mesh->number_of_vertices(), nfs + nft);
    m_A.setFromTriplets(t.begin(), t.end());
    m_C_rows = C;
    m_Ct_rows = C.transpose();
    m_source_corners = corners(*source.interpolation);
    m_target_corners = corners(*target.interpolation);
    m_source_incidence = Incidence(m_source_corners, source.mesh->number_of_vertices());
    m_target_incidence = Incidence(m_target_corners, target.mesh->number_of_vertices());
  }

  /// out += gamma H y, matrix-free (appendix B: products with the low-rank factors only).
  /// With all m test functions at once: the face values \f$ h = \langle y, q_i \rangle \f$
  /// (one side at a time, in a buffer of |F| x m) are interpolated to the vertices, mapped
  /// by C, weighted by the mass, and gathered back to the faces; \f$ A^T M A h \f$ is never
  /// stored per face.
  ///
  /// Every entry of the result is computed by one thread in a fixed order (the vertices
  /// gather their faces instead of the faces scattering to their vertices), so that it is the
  /// same whatever `threads()`.
  void apply(double gamma, const Eigen::VectorXd& y, Eigen::VectorXd& out) const override
  {
    const int nfs = static_cast<int>(m_Qs_even.rows()), nft = static_cast<int>(m_Qt_even.rows());
    const int m = static_cast<int>(m_Qs_even.cols());
    if(m == 0) return;
    const int nvs = m_source.mesh->number_of_vertices(), nvt = m_target.mesh->number_of_vertices();
    const int threads = internal::thread_count(m_threads);
    const double* ys = y.data() + m_source.offset;
    const double* yt = y.data() + m_target.offset;
    // u = I_s h_s
    face_values(m_Qs_even, m_Qs_odd, ys, threads, m_h);
    m_u.resize(nvs, m);
    internal::parallel_for(nvs, threads, block, [&](int a, int b) {
      for(int v = a; v < b; ++v) {
        double* uv = m_u.data() + std::size_t(v) * m;
        std::fill(uv, uv + m, 0.);
        interpolate_at(m_source_incidence, v, m_h, 1., uv);
      }
    });
    // r = M_t (C u - I_t h_t)
    face_values(m_Qt_even, m_Qt_odd, yt, threads, m_h);
    m_r.resize(nvt, m);
    const Eigen::VectorXd& mass = *m_target.mass;
    internal::parallel_for(nvt, threads, block, [&](int a, int b) {
      for(int v = a; v < b; ++v) {
        double* rv = m_r.data() + std::size_t(v) * m;
        row_product(m_C_rows, v, m_u, rv);
        interpolate_at(m_target_incidence, v, m_h, -1., rv);
        for(int j = 0; j < m; ++j) rv[j] *= mass(v);
      }
    });
    // A^T r = [I_s^T C^T r; -I_t^T r], then the inner products with the q's
    internal::parallel_for(nvs, threads, block, [&](int a, int b) {
      for(int v = a; v < b; ++v) row_product(m_Ct_rows, v, m_r, m_u.data() + std::size_t(v) * m);
    });
    const double g = gamma * m_nu;
    gather(m_source_corners, m_Qs_even, m_Qs_odd, m_u, nfs, g, out.data() + m_source.offset, threads);
    gather(m_target_corners, m_Qt_even, m_Qt_odd, m_r, nft, -g, out.data() + m_target.offset, threads);
  }

  /// Adds to `d` (one entry per face of the global unknowns) gamma times the isotropic part
  /// (half the trace) of the 2x2 diagonal blocks of the Hessian: the part of the
  /// consistency Hessian that the complex preconditioner can hold.
  void add_isotropic_diagonal(double gamma, Eigen::VectorXd& d) const override
  {
    const int nfs = static_cast<int>(m_Qs_even.rows()), nft = static_cast<int>(m_Qt_even.rows());
    const Eigen::VectorXd& M = *m_target.mass;
    auto column_dot = [&](int r, int c) {
      double s = 0.;
      Sparse_matrix::InnerIterator a(m_A, r), b(m_A, c);
      while(a && b) {
        if(a.row() < b.row()) ++a;
        else if(b.row() < a.row()) ++b;
        else {
          s += a.value() * b.value() * M(a.row());
          ++a;
          ++b;
        }
      }
      return s;
    };
    const double g = gamma * m_nu;
    for(int k = 0; k < nfs; ++k)
      d(m_source.offset / 2 + k) += 0.5 * g * column_dot(k, k) * (m_Qs_even.row(k).squaredNorm() + m_Qs_odd.row(k).squaredNorm());
    for(int k = 0; k < nft; ++k)
      d(m_target.offset / 2 + k) +=
          0.5 * g * column_dot(nfs + k, nfs + k) * (m_Qt_even.row(k).squaredNorm() + m_Qt_odd.row(k).squaredNorm());
    if(m_source.offset == m_target.offset && nfs == nft)
      for(int k = 0; k < nfs; ++k) // cross terms of the same face in both slots
        d(m_source.offset / 2 + k) += g * column_dot(k, nfs + k) *
                                      (m_Qs_even.row(k).dot(m_Qt_even.row(k)) + m_Qs_odd.row(k).dot(m_Qt_odd.row(k)));
  }

  /// the faces coupled by the term, as pairs (global face indices), for the block structure
  void for_each_coupling(const std::function<void(int, int)>& f) const override
  {
    const int nfs = static_cast<int>(m_Qs_even.rows());
    const Eigen::SparseMatrix<double, Eigen::RowMajor> A_rows = m_A;
    for(int v = 0; v < A_rows.outerSize(); ++v) {
      int first = -1;
      for(Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(A_rows, v); it; ++it) {
        const int c = static_cast<int>(it.col());
        const int face = c < nfs ? m_source.offset / 2 + c : m_target.offset / 2 + (c - nfs);
        if(first < 0) first = face;
        else f(first, face);
      }
    }
  }

  int number_of_test_functions() const override { return static_cast<int>(m_Qs_even.cols()); }
  double normalization() const override { return m_nu; }
  bool has_sparse_residuals() const override { return true; }

  /// One block per target vertex v: the m residuals \f$ \sqrt{\gamma \nu M_v}\, (A Q_i y)_v \f$
  /// of the test functions, over the faces of row v of A (both slots of a face merged when
  /// source and target are the same shape).
  void for_each_residual_block(double gamma,
                               const std::function<void(const std::vector<int>&, const Eigen::MatrixXd&)>& f) const override
  {
    const int nfs = static_cast<int>(m_Qs_even.rows());
    const int m = static_cast<int>(m_Qs_even.cols());
    if(m == 0 || !(gamma * m_nu > 0.)) return;
    const Eigen::SparseMatrix<double, Eigen::RowMajor> A_rows = m_A;
    const Eigen::VectorXd& M = *m_target.mass;
    std::vector<int> faces;
    Eigen::MatrixXd W;
    for(int v = 0; v < A_rows.outerSize(); ++v) {
      const double s = std::sqrt(gamma * m_nu * M(v));
      faces.clear();
      for(Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(A_rows, v); it; ++it) {
        const int c = static_cast<int>(it.col());
        const int face = c < nfs ? m_source.offset / 2 + c : m_target.offset / 2 + (c - nfs);
        if(std::find(faces.begin(), faces.end(), face) == faces.end()) faces.push_back(face);
      }
      if(faces.empty()) continue;
      W.setZero(m, 2 * Eigen::Index(faces.size()));
      for(Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(A_rows, v); it; ++it) {
        const int c = static_cast<int>(it.col());
        const bool source_slot = c < nfs;
        const int face = source_slot ? m_source.offset / 2 + c : m_target.offset / 2 + (c - nfs);
        const int j = static_cast<int>(std::find(faces.begin(), faces.end(), face) - faces.begin());
        const Row_matrix& Q0 = source_slot ? m_Qs_even : m_Qt_even;
        const Row_matrix& Q1 = source_slot ? m_Qs_odd : m_Qt_odd;
        const int row = source_slot ? c : c - nfs;
        W.col(2 * j) += (s * it.value()) * Q0.row(row).transpose();
        W.col(2 * j + 1) += (s * it.value()) * Q1.row(row).transpose();
      }
      f(faces, W);
    }
  }

  /// Adds \f$ \gamma \f$ times the Hessian to `triplets` (indices in the global y).
  void add_hessian(double gamma, std::vector<Eigen::Triplet<double> >& triplets) const
  {
    const int nfs = static_cast<int>(m_Qs_even.rows());
    Sparse_matrix MA = m_A;
    const Eigen::VectorXd& M = *m_target.mass;
    for(int k = 0; k < MA.outerSize(); ++k)
      for(Sparse_matrix::InnerIterator it(MA, k); it; ++it) it.valueRef() *= M(it.row());
    const Sparse_matrix K = Sparse_matrix(m_A.transpose()) * MA;
    triplets.reserve(triplets.size() + 4 * K.nonZeros());
    const double scale = gamma * m_nu;
    for(int c = 0; c < K.outerSize(); ++c) {
      const bool cs = c < nfs;
      const Row_matrix& Qc0 = cs ? m_Qs_even : m_Qt_even;
      const Row_matrix& Qc1 = cs ? m_Qs_odd : m_Qt_odd;
      const int gc = cs ? c : c - nfs;
      const int oc = (cs ? m_source.offset : m_target.offset) + 2 * gc;
      for(Sparse_matrix::InnerIterator it(K, c); it; ++it) {
        const int r = static_cast<int>(it.row());
        const bool rs = r < nfs;
        const Row_matrix& Qr0 = rs ? m_Qs_even : m_Qt_even;
        const Row_matrix& Qr1 = rs ? m_Qs_odd : m_Qt_odd;
        const int gr = rs ? r : r - nfs;
        const int orow = (rs ? m_source.offset : m_target.offset) + 2 * gr;
        const double k = scale * it.value();
        for(int a = 0; a < 2; ++a)
          for(int b = 0; b < 2; ++b)
            triplets.emplace_back(orow + a, oc + b, k * (a ? Qr1 : Qr0).row(gr).dot((b ? Qc1 : Qc0).row(gc)));
      }
    }
  }

  /// The energy \f$ E = \frac12 y^T H y \f$ of the field y (global indexing), by one
  /// product with the Hessian (on `threads()` threads, the same whatever their count).
  double energy(const Eigen::VectorXd& y) const override
  {
    Eigen::VectorXd Hy = Eigen::VectorXd::Zero(y.size());
    apply(1., y, Hy);
    return 0.5 * y.dot(Hy);
  }

  /// The same energy from its definition, residual by residual and test function by test
  /// function, serially: slower than `energy()`, and independent of the Hessian products.
  double energy_from_residuals(const Eigen::VectorXd& y) const
  {
    const int nfs = static_cast<int>(m_Qs_even.rows()), nft = static_cast<int>(m_Qt_even.rows());
    const Eigen::VectorXd& M = *m_target.mass;
    double e = 0.;
    Eigen::VectorXd h(nfs + nft);
    for(int i = 0; i < m_Qs_even.cols(); ++i) {
      for(int k = 0; k < nfs; ++k)
        h(k) = m_Qs_even(k, i) * y(m_source.offset + 2 * k) + m_Qs_odd(k, i) * y(m_source.offset + 2 * k + 1);
      for(int k = 0; k < nft; ++k)
        h(nfs + k) = m_Qt_even(k, i) * y(m_target.offset + 2 * k) + m_Qt_odd(k, i) * y(m_target.offset + 2 * k + 1);
      const Eigen::VectorXd r = m_A * h;
      e += r.cwiseAbs2().dot(M);
    }
    return 0.5 * m_nu * e;
  }

private:
  typedef internal::Row_major_matrix Row_matrix;
  struct Corner
  {
    int vertex;
    double weight; // of the face in the interpolation to the vertex (0: unused slot)
  };

  // the entries of every column (face) of an interpolation matrix, 3 slots per face
  static std::vector<Corner> corners(const Sparse_matrix& I)
  {
    std::vector<Corner> c(3 * I.cols(), Corner{0, 0.});
    for(int f = 0; f < I.outerSize(); ++f) {
      int k = 0;
      for(Sparse_matrix::InnerIterator it(I, f); it && k < 3; ++it, ++k) c[3 * f + k] = Corner{int(it.row()), it.value()};
    }
    return c;
  }

  // the faces of every vertex in an interpolation, with their weights, in face order
  struct Incidence
  {
    std::vector<int> start;  // per vertex, into face and weight (one past the last vertex too)
    std::vector<int> face;
    std::vector<double> weight;
    Incidence() = default;
    Incidence(const std::vector<Corner>& c, int vertices) : start(std::size_t(vertices) + 1, 0)
    {
      for(const Corner& cr : c)
        if(cr.weight != 0.) ++start[std::size_t(cr.vertex) + 1];
      for(int v = 0; v < vertices; ++v) start[std::size_t(v) + 1] += start[std::size_t(v)];
      face.resize(std::size_t(start.back()));
      weight.resize(face.size());
      std::vector<int> next(start.begin(), start.end() - 1);
      for(std::size_t k = 0; k < c.size(); ++k) // in face order
        if(c[k].weight != 0.) {
          const int at = next[std::size_t(c[k].vertex)]++;
          face[std::size_t(at)] = static_cast<int>(k / 3);
          weight[std::size_t(at)] = c[k].weight;
        }
    }
  };

  // the rows of the parallel products: vertices per block
  static constexpr int block = 1024;

  // h.row(f) = y_f0 Q0.row(f) + y_f1 Q1.row(f) for every face f
  static void face_values(const Row_matrix& Q0, const Row_matrix& Q1, const double* y, int threads, Row_matrix& h)
  {
    const int nf = static_cast<int>(Q0.rows()), m = static_cast<int>(Q0.cols());
    h.resize(nf, m);
    internal::parallel_for(nf, threads, block, [&](int a, int b) {
      for(int f = a; f < b; ++f) {
        const double y0 = y[2 * f], y1 = y[2 * f + 1];
        const double* q0 = Q0.data() + std::size_t(f) * m;
        const double* q1 = Q1.data() + std::size_t(f) * m;
        double* hf = h.data() + std::size_t(f) * m;
        for(int j = 0; j < m; ++j) hf[j] = y0 * q0[j] + y1 * q1[j];
      }
    });
  }

  // x += sign * sum_f I(v, f) h.row(f) over the faces f of v
  static void interpolate_at(const Incidence& inc, int v, const Row_matrix& h, double sign, double* x)
  {
    const int m = static_cast<int>(h.cols());
    for(int k = inc.start[std::size_t(v)]; k < inc.start[std::size_t(v) + 1]; ++k) {
      const double w = sign * inc.weight[std::size_t(k)];
      const double* hf = h.data() + std::size_t(inc.face[std::size_t(k)]) * m;
      for(int j = 0; j < m; ++j) x[j] += w * hf[j];
    }
  }

  // x = row v of A times X (A by rows, X with m columns)
  static void row_product(const Eigen::SparseMatrix<double, Eigen::RowMajor>& A, int v, const Row_matrix& X, double* x)
  {
    const int m = static_cast<int>(X.cols());
    std::fill(x, x + m, 0.);
    for(Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(A, v); it; ++it) {
      const double c = it.value();
      const double* xs = X.data() + std::size_t(it.col()) * m;
      for(int j = 0; j < m; ++j) x[j] += c * xs[j];
    }
  }

  // out_f += scale [<z_f, Q0.row(f)>, <z_f, Q1.row(f)>], z_f = sum_v I(v, f) x.row(v)
  static void gather(const std::vector<Corner>& c, const Row_matrix& Q0, const Row_matrix& Q1, const Row_matrix& x,
                     int nf, double scale, double* out, int threads)
  {
    const int m = static_cast<int>(Q0.cols());
    internal::parallel_for(nf, threads, block, [&](int begin, int end) {
      std::vector<double> z(static_cast<std::size_t>(m));
      for(int f = begin; f < end; ++f) {
        std::fill(z.begin(), z.end(), 0.);
        for(int k = 0; k < 3; ++k) {
          const Corner& cr = c[3 * f + k];
          if(cr.weight == 0.) continue;
          const double* xv = x.data() + std::size_t(cr.vertex) * m;
          for(int j = 0; j < m; ++j) z[std::size_t(j)] += cr.weight * xv[j];
        }
        const double* q0 = Q0.data() + std::size_t(f) * m;
        const double* q1 = Q1.data() + std::size_t(f) * m;
        double s0 = 0., s1 = 0.;
        for(int j = 0; j < m; ++j) {
          s0 += z[std::size_t(j)] * q0[j];
          s1 += z[std::size_t(j)] * q1[j];
        }
        out[2 * f] += scale * s0;
        out[2 * f + 1] += scale * s1;
      }
    });
  }

  // the weighted power gradients per face and component, |F| x m
  Row_matrix m_Qs_even, m_Qs_odd, m_Qt_even, m_Qt_odd;
  mutable Row_matrix m_u, m_r, m_h; // scratch buffers of apply()
  // C and C^T by rows, and the interpolation weights by face, for the products of apply()
  Eigen::SparseMatrix<double, Eigen::RowMajor> m_C_rows, m_Ct_rows;
  std::vector<Corner> m_source_corners, m_target_corners;
  Incidence m_source_incidence, m_target_incidence; // the same by vertex
  Consistency_shape m_source, m_target;
  Sparse_matrix m_A;
  double m_nu = 0.;
};

/// \ingroup PkgConsistentCrossFieldsRef
/// One consistency term in a reduced basis (paper eq. 6 and eq. 10; SPEC 3): with
/// \f$ B_s, B_t \f$ the first \f$ k_s, k_t \f$ Laplace-Beltrami eigenfunctions of the source
/// and the target (M-orthonormal), \f$ B^+ = B^T M \f$ and the functional map
/// \f$ C \in \mathbb{R}^{k_t \times k_s} \f$,
/// \f[ E = \frac{\nu}{2} \sum_i \| C\, B_s^+ \tilde D_s(B_s f_i)\, y_s - B_t^+ \tilde D_t(B_t C f_i)\, y_t \|^2 \f]
/// with the same test functions, weights and normalization \f$ \nu \f$ as
/// `Full_basis_consistency_term` (of which it is the projection: the two agree as the bases
/// grow to the whole space).
///
/// Every \f$ G_i = C D(f_i) - D(C f_i) \f$ is a dense \f$ k_t \times 2|F| \f$ matrix, and the
/// Hessian \f$ \sum_i G_i^T G_i \f$ is dense: neither is formed. With
/// \f$ \Psi = I_V^{F\,T} M B \f$ (\f$ |F| \times k \f$) and the face values
/// \f$ h = \langle y, q_i \rangle \f$ of all test functions at once (\f$ |F| \times m \f$), the
/// residuals of all test functions are the \f$ k_t \times m \f$ matrix
/// \f$ R = C \Psi_s^T h_s - \Psi_t^T h_t \f$: a product costs four dense matrix products of
/// size \f$ k \times |F| \times m \f$ (appendix B).
class Reduced_basis_consistency_term : public Consistency_term
{
public:
  /// `source_basis` (\f$ |V_s| \times k_s \f$) and `target_basis` (\f$ |V_t| \times k_t \f$) are
  /// orthonormal for the shapes' masses; `test_functions` are coefficient vectors in the
  /// source basis (\f$ k_s \times m \f$), with weights \f$ c_i \f$.
  Reduced_basis_consistency_term(const Consistency_shape& source, const Consistency_shape& target,
                                 const Eigen::MatrixXd& C, const Eigen::MatrixXd& source_basis,
                                 const Eigen::MatrixXd& target_basis, const Eigen::MatrixXd& test_functions,
                                 const Eigen::VectorXd& weights, double strength = 1.)
      : m_source(source), m_target(target), m_C(C), m_Ct(C.transpose())
  {
    const double norm = internal::power_gradients(*source.mesh, *source.frames, source_basis * test_functions,
                                                  weights, m_Qs_even, m_Qs_odd);
    internal::power_gradients(*target.mesh, *target.frames, target_basis * (C * test_functions), weights, m_Qt_even,
                              m_Qt_odd);
    m_nu = norm > 0. ? strength / norm : 0.;
    m_Psi_s = mass_weighted_face_values(*source.interpolation, *source.mass, source_basis);
    m_Psi_t = mass_weighted_face_values(*target.interpolation, *target.mass, target_basis);
  }

  void apply(double gamma, const Eigen::VectorXd& y, Eigen::VectorXd& out) const override
  {
    const Eigen::MatrixXd R = residuals(y);
    const double g = gamma * m_nu;
    // the adjoint: face values Psi_s C^T R and -Psi_t R, against the q's, chunk by chunk
    adjoint(m_Psi_s, m_Ct * R, m_Qs_even, m_Qs_odd, g, out.data() + m_source.offset);
    adjoint(m_Psi_t, R, m_Qt_even, m_Qt_odd, -g, out.data() + m_target.offset);
  }

  void add_isotropic_diagonal(double gamma, Eigen::VectorXd& d) const override
  {
    const int nfs = static_cast<int>(m_Qs_even.rows()), nft = static_cast<int>(m_Qt_even.rows());
    const double g = gamma * m_nu;
    // the column of face f (component c) in G_i is C Psi_s(f,:)^T q_{i,f,c} (source slot)
    // and -Psi_t(f,:)^T q'_{i,f,c} (target slot)
    const Eigen::MatrixXd P = m_Psi_s * m_Ct; // |F_s| x k_t, rows (C Psi_s(f,:)^T)^T
    for(int f = 0; f < nfs; ++f)
      d(m_source.offset / 2 + f) +=
          0.5 * g * P.row(f).squaredNorm() * (m_Qs_even.row(f).squaredNorm() + m_Qs_odd.row(f).squaredNorm());
    for(int f = 0; f < nft; ++f)
      d(m_target.offset / 2 + f) +=
          0.5 * g * m_Psi_t.row(f).squaredNorm() * (m_Qt_even.row(f).squaredNorm() + m_Qt_odd.row(f).squaredNorm());
    if(m_source.offset == m_target.offset && nfs == nft)
      for(int f = 0; f < nfs; ++f) // cross terms of the same face in both slots
        d(m_source.offset / 2 + f) -= g * P.row(f).dot(m_Psi_t.row(f)) *
                                      (m_Qs_even.row(f).dot(m_Qt_even.row(f)) + m_Qs_odd.row(f).dot(m_Qt_odd.row(f)));
  }

  /// the term couples every face of both shapes (its Hessian is dense)
  void for_each_coupling(const std::function<void(int, int)>& f) const override
  {
    const int nfs = static_cast<int>(m_Qs_even.rows()), nft = static_cast<int>(m_Qt_even.rows());
    const int first = m_source.offset / 2;
    for(int k = 1; k < nfs; ++k) f(first, first + k);
    for(int k = 0; k < nft; ++k) f(first, m_target.offset / 2 + k);
  }

  double energy(const Eigen::VectorXd& y) const override { return 0.5 * m_nu * residuals(y).squaredNorm(); }
  int number_of_test_functions() const override { return static_cast<int>(m_Qs_even.cols()); }
  double normalization() const override { return m_nu; }

private:
  typedef internal::Row_major_matrix Row_matrix;

  // Psi = I^T M B, column by column
  static Eigen::MatrixXd mass_weighted_face_values(const Sparse_matrix& I, const Eigen::VectorXd& M, const Eigen::MatrixXd& B)
  {
    const Eigen::SparseMatrix<double, Eigen::RowMajor> It = I.transpose();
    Eigen::MatrixXd Psi(It.rows(), B.cols());
    for(Eigen::Index j = 0; j < B.cols(); ++j) Psi.col(j) = It * M.cwiseProduct(B.col(j));
    return Psi;
  }

  // R = C Psi_s^T h_s - Psi_t^T h_t, k_t x m
  Eigen::MatrixXd residuals(const Eigen::VectorXd& y) const
  {
    Eigen::MatrixXd R = m_C * project(m_Psi_s, m_Qs_even, m_Qs_odd, y.data() + m_source.offset);
    R.noalias() -= project(m_Psi_t, m_Qt_even, m_Qt_odd, y.data() + m_target.offset);
    return R;
  }

  // The products run over chunks of faces small enough for the cache, on `threads()`
  // threads: h is never stored whole, and the partial products of the chunks are added in
  // chunk order, so that the result does not depend on the number of threads.
  static constexpr int chunk = 2048;

  // Psi^T h, h_f = y_f0 Q0.row(f) + y_f1 Q1.row(f): k x m
  Eigen::MatrixXd project(const Eigen::MatrixXd& Psi, const Row_matrix& Q0, const Row_matrix& Q1, const double* y) const
  {
    const int n = static_cast<int>(Q0.rows()), m = static_cast<int>(Q0.cols());
    const int chunks = (n + chunk - 1) / chunk;
    std::vector<Eigen::MatrixXd> partial(std::size_t((std::max)(chunks, 1)), Eigen::MatrixXd::Zero(Psi.cols(), m));
    internal::parallel_for(n, internal::thread_count(m_threads), chunk, [&](int a, int b) {
      Row_matrix h(b - a, m);
      for(int f = a; f < b; ++f) h.row(f - a) = y[2 * f] * Q0.row(f) + y[2 * f + 1] * Q1.row(f);
      partial[std::size_t(a / chunk)].noalias() = Psi.middleRows(a, b - a).transpose() * h;
    });
    for(std::size_t c = 1; c < partial.size(); ++c) partial[0] += partial[c];
    return partial[0];
  }

  // out_f += scale [<z_f, Q0.row(f)>, <z_f, Q1.row(f)>] with z = Psi X (|F| x m)
  void adjoint(const Eigen::MatrixXd& Psi, const Eigen::MatrixXd& X, const Row_matrix& Q0, const Row_matrix& Q1,
               double scale, double* out) const
  {
    internal::parallel_for(static_cast<int>(Q0.rows()), internal::thread_count(m_threads), chunk, [&](int a, int b) {
      const Row_matrix z = Psi.middleRows(a, b - a) * X;
      for(int f = a; f < b; ++f) {
        out[2 * f] += scale * z.row(f - a).dot(Q0.row(f));
        out[2 * f + 1] += scale * z.row(f - a).dot(Q1.row(f));
      }
    });
  }

  Consistency_shape m_source, m_target;
  Eigen::MatrixXd m_C, m_Ct;
  Eigen::MatrixXd m_Psi_s, m_Psi_t;
  Row_matrix m_Qs_even, m_Qs_odd, m_Qt_even, m_Qt_odd;
  double m_nu = 0.;
};

} // namespace Consistent_cross_fields
} // namespace CGAL

#endif
