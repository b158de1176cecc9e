// Conformal curvature flow (Crane, Pinkall, Schröder 2013), with the vertex-based discrete spin
// transformation of Crane, Pinkall, Schröder 2011. One step on the unit-area copy:
//   1. H per vertex from the cotan Laplacian; the flow direction v = −H, for k ≥ 1 high-pass filtered
//      v ← v − (M + σK)⁻¹ M v with K = −L (k = 1) or L M⁻¹ L (k = 2), i.e. v − (I + σ(−Δ)^k)⁻¹ v;
//   2. the curvature change ρ = t·v per face, with its components along 1 and the face normal removed (the
//      constraints that keep the transformed surface closed; a round sphere is then a fixed point);
//   3. λ = the eigenvector of the smallest eigenvalue of the quaternionic Dirac-type operator (D − ρ), a
//      4|V|×4|V| real symmetric positive semi-definite matrix, by inverse power iteration on its LDLT;
//   4. new edge vectors ẽ = λ̄ e λ (averaged over the edge's ends), positions from the Poisson problem
//      L f̃ = ∇·ẽ with the current cotan Laplacian; then back to the input's area and centroid.
#include <Eigen/SparseCholesky>
#include <cmath>
#include <complex>
#include <numbers>

#include "core/error.h"
#include "flow/flow_common.h"

namespace flowfold::flow_detail {
namespace {

struct Quat {
  double w = 0.0;
  Vec3 v = Vec3::Zero();
};
Quat operator*(const Quat& a, const Quat& b) {
  return {a.w * b.w - a.v.dot(b.v), a.w * b.v + b.w * a.v + a.v.cross(b.v)};
}
Quat operator*(const Quat& q, double s) { return {q.w * s, q.v * s}; }
Quat operator+(const Quat& a, const Quat& b) { return {a.w + b.w, a.v + b.v}; }
Quat conj(const Quat& q) { return {q.w, -q.v}; }

// Quaternions as 2×2 complex matrices: with λ = w1 + j w2 (w1, w2 ∈ ℂ), left multiplication by
// q = a + bi + cj + dk = z1 + j z2 (z1 = a + bi, z2 = c − di) is the complex-linear map
// [[z1, −z̄2], [z2, z̄1]] on (w1, w2). A quaternionic Hermitian matrix becomes a 2|V|×2|V| complex Hermitian
// one, which factors about twice as fast as the equivalent 4|V|×4|V| real symmetric matrix.
using Complex = std::complex<double>;
using ComplexSparse = Eigen::SparseMatrix<Complex>;

void add_block(std::vector<Eigen::Triplet<Complex>>& out, int I, int J, const Quat& q) {
  const Complex z1(q.w, q.v.x()), z2(q.v.y(), -q.v.z());
  out.emplace_back(2 * I, 2 * J, z1);
  out.emplace_back(2 * I, 2 * J + 1, -std::conj(z2));
  out.emplace_back(2 * I + 1, 2 * J, z2);
  out.emplace_back(2 * I + 1, 2 * J + 1, std::conj(z1));
}

Quat quat_from(const Eigen::VectorXcd& x, int i) {
  const Complex w1 = x[2 * i], w2 = x[2 * i + 1];
  return {w1.real(), Vec3(w1.imag(), w2.real(), -w2.imag())};
}

// Removes from rho (per face) its area-weighted components along 1, N_x, N_y, N_z (Gram–Schmidt).
void project_constraints(Eigen::VectorXd& rho, const std::vector<double>& area, const std::vector<Vec3>& normal) {
  const Eigen::Index n = rho.size();
  std::vector<Eigen::VectorXd> basis;
  for (int b = 0; b < 4; ++b) {
    Eigen::VectorXd u(n);
    for (Eigen::Index f = 0; f < n; ++f) u[f] = b == 0 ? 1.0 : normal[f][b - 1];
    auto dot = [&](const Eigen::VectorXd& x, const Eigen::VectorXd& y) {
      double s = 0.0;
      for (Eigen::Index f = 0; f < n; ++f) s += area[f] * x[f] * y[f];
      return s;
    };
    for (const Eigen::VectorXd& q : basis) u -= dot(u, q) * q;
    const double len = std::sqrt(dot(u, u));
    if (!(len > 1e-9)) continue;
    u /= len;
    rho -= dot(rho, u) * u;
    basis.push_back(std::move(u));
  }
}

class CcfFlow final : public Flow {
 public:
  CcfFlow(int k, const Mesh& mesh, const FlowOptions& options)
      : k_(k), faces_(mesh.faces), input_(placement_of(mesh.positions, mesh.faces)),
        iterations_(std::max(1, options.ccf_power_iterations)) {
    // The l-th eigenvalue of −Δ on the unit-area sphere is 4π l(l+1): σ = 1/(24π)^k halves the l = 2 mode.
    const double base = 1.0 / (24.0 * std::numbers::pi);
    sigma_ = options.ccf_sigma > 0.0 ? options.ccf_sigma : (k == 1 ? base : base * base);
  }
  FlowKind kind() const override { return k_ == 0 ? FlowKind::kCcf0 : k_ == 1 ? FlowKind::kCcf1 : FlowKind::kCcf2; }
  double t_min() const override { return 1e-3; }
  double t_max() const override { return 0.95; }  // explicit Euler in curvature: t < 1
  double energy(const std::vector<Vec3>& positions) const override { return willmore_energy(positions, faces_); }

  std::vector<Vec3> step(const std::vector<Vec3>& positions, double t) override {
    require_step_size(kind(), t, t_max());
    const std::vector<Vec3> X = normalized(positions, faces_);
    const int nv = static_cast<int>(X.size());
    const int nf = static_cast<int>(faces_.size());
    const SparseMatrix L = cotan_laplacian(X, faces_);
    const Eigen::VectorXd m = mass_diagonal(X, faces_, MassKind::kMixedVoronoi);
    const Eigen::VectorXd v = flow_direction(X, L, m);

    // Step 2: ρ per face.
    const std::vector<double> area = face_areas(X, faces_);
    const std::vector<Vec3> normal = face_normals(X, faces_);
    Eigen::VectorXd rho(nf);
    for (int f = 0; f < nf; ++f) rho[f] = t * (v[faces_[f][0]] + v[faces_[f][1]] + v[faces_[f][2]]) / 3.0;
    project_constraints(rho, area, normal);

    // Step 3: the Dirac-type operator, as the matrix of the quadratic form Σ_f |(D − ρ)λ|² on face f.
    std::vector<Eigen::Triplet<Complex>> triplets;
    triplets.reserve(static_cast<std::size_t>(nf) * 9 * 4 + static_cast<std::size_t>(nv) * 2);
    for (int f = 0; f < nf; ++f) {
      const Triangle& tri = faces_[f];
      const double A = area[f];
      Quat e[3];
      for (int c = 0; c < 3; ++c) e[c] = {0.0, X[tri[(c + 2) % 3]] - X[tri[(c + 1) % 3]]};  // edge opposite c
      // A degenerate face keeps its pattern (same symbolic factorisation every step) with zero values.
      const bool ok = A > 1e-14;
      const double a = ok ? -1.0 / (4.0 * A) : 0.0;
      const double b = ok ? rho[f] / 6.0 : 0.0;
      const double c0 = ok ? A * rho[f] * rho[f] / 9.0 : 0.0;
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) {
          Quat q = e[i] * e[j];
          q.w = a * q.w + c0;
          q.v = a * q.v + b * (e[j].v - e[i].v);
          add_block(triplets, tri[i], tri[j], q);
        }
      }
    }
    for (int i = 0; i < 2 * nv; ++i) triplets.emplace_back(i, i, Complex(1e-10, 0.0));  // PSD → definite
    ComplexSparse E(2 * nv, 2 * nv);
    E.setFromTriplets(triplets.begin(), triplets.end());
    if (!dirac_analyzed_ || E.nonZeros() != dirac_nonzeros_) {
      dirac_.analyzePattern(E);
      dirac_analyzed_ = true;
      dirac_nonzeros_ = E.nonZeros();
    }
    dirac_.factorize(E);
    if (dirac_.info() != Eigen::Success) throw SolverError("ccf: factorisation of the Dirac operator failed");
    Eigen::VectorXcd lambda = Eigen::VectorXcd::Zero(2 * nv);
    for (int i = 0; i < nv; ++i) lambda[2 * i] = 1.0;  // the identity transformation
    const double scale = std::sqrt(static_cast<double>(nv));
    for (int it = 0; it < iterations_; ++it) {
      Eigen::VectorXcd next = dirac_.solve(lambda);
      const double norm = next.norm();
      if (!(norm > 0.0) || !std::isfinite(norm)) throw SolverError("ccf: inverse power iteration diverged");
      next *= scale / norm;
      const double change = (next - lambda).norm() / scale;
      lambda = std::move(next);
      if (change < 1e-10) break;
    }

    // Step 4: new edge vectors and their divergence ω (so that L f̃ = ω reproduces f when λ ≡ 1).
    Eigen::MatrixXd omega = Eigen::MatrixXd::Zero(nv, 3);
    auto quat_at = [&](int i) { return quat_from(lambda, i); };
    for (int f = 0; f < nf; ++f) {
      const Triangle& tri = faces_[f];
      for (int c = 0; c < 3; ++c) {
        const int i = tri[c], j = tri[(c + 1) % 3];
        const Vec3& o = X[tri[(c + 2) % 3]];
        const Vec3 u = X[i] - o, w = X[j] - o;
        const double sin_area = u.cross(w).norm();
        const double cot = sin_area > 1e-300 ? u.dot(w) / sin_area : 0.0;
        const Quat li = quat_at(i), lj = quat_at(j);
        const Quat e{0.0, X[j] - X[i]};
        const Quat et = conj(li) * e * li * (1.0 / 3.0) + conj(li) * e * lj * (1.0 / 6.0) +
                        conj(lj) * e * li * (1.0 / 6.0) + conj(lj) * e * lj * (1.0 / 3.0);
        const Vec3 d = 0.5 * cot * et.v;
        omega.row(i) += d.transpose();
        omega.row(j) -= d.transpose();
      }
    }
    SparseMatrix K = -L;
    for (int i = 0; i < nv; ++i) K.coeffRef(i, i) += 1e-10;
    poisson_.factorize(K);
    const Eigen::MatrixXd next = poisson_.solve(-omega);
    return placed_like(to_positions(next), faces_, input_);
  }

 private:
  // v = −H per vertex, high-pass filtered for k ≥ 1.
  Eigen::VectorXd flow_direction(const std::vector<Vec3>& X, const SparseMatrix& L, const Eigen::VectorXd& m) {
    const int nv = static_cast<int>(X.size());
    const Eigen::MatrixXd LX = L * to_matrix(X);
    const std::vector<Vec3> normals = vertex_normals(X, faces_, NormalWeight::kArea);
    Eigen::VectorXd v(nv);
    for (int i = 0; i < nv; ++i) {
      const Vec3 hn = m[i] > 0.0 ? Vec3(-0.5 * LX.row(i).transpose() / m[i]) : Vec3::Zero();
      const double h = hn.dot(normals[i]) < 0.0 ? -hn.norm() : hn.norm();
      v[i] = -h;
    }
    if (k_ == 0) return v;
    SparseMatrix M(nv, nv), M_inv(nv, nv);
    M.reserve(Eigen::VectorXi::Constant(nv, 1));
    M_inv.reserve(Eigen::VectorXi::Constant(nv, 1));
    for (int i = 0; i < nv; ++i) {
      M.insert(i, i) = m[i];
      M_inv.insert(i, i) = m[i] > 0.0 ? 1.0 / m[i] : 0.0;
    }
    const SparseMatrix K = k_ == 1 ? SparseMatrix(-L) : SparseMatrix(L * M_inv * L);
    const SparseMatrix A = M + sigma_ * K;
    filter_.factorize(A);
    const Eigen::VectorXd low = filter_.solve(m.cwiseProduct(v));
    return v - low;
  }

  int k_;
  std::vector<Triangle> faces_;
  Placement input_;
  int iterations_;
  double sigma_ = 0.0;
  SymmetricSolver poisson_, filter_;
  Eigen::SimplicialLDLT<ComplexSparse> dirac_;
  bool dirac_analyzed_ = false;
  Eigen::Index dirac_nonzeros_ = 0;
};

}  // namespace

std::unique_ptr<Flow> make_ccf(int k, const Mesh& mesh, const FlowOptions& options) {
  return std::make_unique<CcfFlow>(k, mesh, options);
}

}  // namespace flowfold::flow_detail
