#include <doctest/doctest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <numbers>

#include "flow/intrinsic_delaunay.h"
#include "flow_meshes.h"
#include "mesh/generators_shapes.h"
#include "mesh/generators.h"
#include "mesh/operators.h"

using namespace flowfold;
using std::numbers::pi;

TEST_CASE("cotan Laplacian: symmetric, negative semi-definite, annihilates constants") {
  const Mesh m = test::make_bumpy_sphere(2);
  const SparseMatrix L = cotan_laplacian(m.positions, m.faces);
  CHECK((SparseMatrix(L.transpose()) - L).norm() < 1e-12);
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(m.num_vertices());
  CHECK((L * ones).norm() < 1e-10);
  // x^T L x ≤ 0 for a few deterministic test vectors; −x^T L x equals the Dirichlet energy Σ w (x_i − x_j)².
  for (int c = 0; c < 3; ++c) {
    Eigen::VectorXd x(m.num_vertices());
    for (int i = 0; i < m.num_vertices(); ++i) x[i] = m.positions[i][c] + 0.3 * std::sin(5.0 * i);
    CHECK(x.dot(L * x) <= 1e-12);
  }
}

TEST_CASE("unit sphere: area 4π, mean curvature 1, Σ angle deficits = 4π, λ_max positive") {
  const Mesh m = make_icosphere(4);
  CHECK(total_area(m.positions, m.faces) == doctest::Approx(4.0 * pi).epsilon(0.01));
  for (MassKind kind : {MassKind::kBarycentric, MassKind::kMixedVoronoi}) {
    CHECK(mass_diagonal(m.positions, m.faces, kind).sum() == doctest::Approx(total_area(m.positions, m.faces)));
  }
  const Eigen::VectorXd H = mean_curvature(m.positions, m.faces);
  CHECK(H.minCoeff() > 0.97);
  CHECK(H.maxCoeff() < 1.03);
  // The mean curvature normal points outward (along the position on the unit sphere).
  const auto hn = mean_curvature_normal(m.positions, m.faces);
  for (int i = 0; i < m.num_vertices(); ++i) CHECK(hn[i].dot(m.positions[i]) > 0.9);
  CHECK(angle_deficits(m.positions, m.faces).sum() == doctest::Approx(4.0 * pi).epsilon(1e-10));
  CHECK(willmore_energy(m.positions, m.faces) == doctest::Approx(4.0 * pi).epsilon(0.03));
  // Vertex normals: both weightings agree with the radial direction.
  for (NormalWeight w : {NormalWeight::kArea, NormalWeight::kAngle}) {
    const auto n = vertex_normals(m.positions, m.faces, w);
    for (int i = 0; i < m.num_vertices(); ++i) CHECK(n[i].dot(m.positions[i]) > 0.999);
  }
}

TEST_CASE("largest eigenvalue: power iteration agrees with the Rayleigh quotient bound and dense solve") {
  const Mesh m = test::make_bumpy_sphere(1);
  const SparseMatrix L = cotan_laplacian(m.positions, m.faces);
  const Eigen::MatrixXd dense = Eigen::MatrixXd(-L);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(dense);
  CHECK(largest_eigenvalue(-L) == doctest::Approx(eig.eigenvalues().maxCoeff()).epsilon(1e-4));
  const Eigen::VectorXd mass = mass_diagonal(m.positions, m.faces);
  const Eigen::VectorXd s = mass.cwiseSqrt().cwiseInverse();
  const Eigen::MatrixXd sym = s.asDiagonal() * dense * s.asDiagonal();  // M^-1/2 (−L) M^-1/2
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> geig(sym);
  CHECK(largest_eigenvalue(-L, mass) == doctest::Approx(geig.eigenvalues().maxCoeff()).epsilon(1e-4));
}

TEST_CASE("flat grid: L annihilates linear functions inside, zero curvature and deficit at interior vertices") {
  const Mesh m = test::make_flat_grid(8);
  const SparseMatrix L = cotan_laplacian(m.positions, m.faces);
  const std::vector<bool> boundary = boundary_vertices(m.num_vertices(), m.faces);
  Eigen::VectorXd f(m.num_vertices());
  for (int i = 0; i < m.num_vertices(); ++i) f[i] = 2.0 * m.positions[i].x() - 3.0 * m.positions[i].y() + 1.0;
  const Eigen::VectorXd Lf = L * f;
  const auto hn = mean_curvature_normal(m.positions, m.faces);
  const Eigen::VectorXd deficit = angle_deficits(m.positions, m.faces, boundary);
  int interior = 0;
  for (int i = 0; i < m.num_vertices(); ++i) {
    if (boundary[i]) continue;
    ++interior;
    CHECK(std::abs(Lf[i]) < 1e-12);
    CHECK(hn[i].norm() < 1e-12);
    CHECK(std::abs(deficit[i]) < 1e-12);
  }
  CHECK(interior == 49);
  // Boundary: the geodesic curvatures of the boundary (π − Σ angles) add up to 2π (Gauss–Bonnet for a disk).
  CHECK(deficit.sum() == doctest::Approx(2.0 * pi));
}

TEST_CASE("cube: deficit π/2 at each corner") {
  const Mesh m = make_cube(2.0);
  const Eigen::VectorXd deficit = angle_deficits(m.positions, m.faces);
  REQUIRE(deficit.size() == 8);
  for (int i = 0; i < 8; ++i) CHECK(deficit[i] == doctest::Approx(pi / 2.0));
  CHECK(total_area(m.positions, m.faces) == doctest::Approx(24.0));
}

TEST_CASE("quasi-conformal distortion: 1 for similarities, the stretch ratio for an axis stretch") {
  const Vec3 a(0, 0, 0), b(1, 0.2, 0), c(0.3, 1, 0.1);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  const Vec3 t(4, -1, 2);
  CHECK(quasi_conformal_distortion(a, b, c, 2.5 * R * a + t, 2.5 * R * b + t, 2.5 * R * c + t) ==
        doctest::Approx(1.0));
  // Stretching x by 3 within the triangle's plane (z ≈ in-plane here only for the flat triangle).
  const Vec3 c2(0.3, 1, 0);
  const Eigen::Vector3d s(3, 1, 1);
  CHECK(quasi_conformal_distortion(a, b, c2, a.cwiseProduct(s), b.cwiseProduct(s), c2.cwiseProduct(s)) ==
        doctest::Approx(3.0));
  // Degenerate target: infinite, never NaN.
  CHECK(std::isinf(quasi_conformal_distortion(a, b, c, a, b, a)));
}

namespace {

// Smallest off-diagonal entry of L (a negative one is a negative cotan weight), leaving out pairs of boundary
// vertices when `boundary` is given: a boundary edge has one triangle, and no flip changes its angle.
double smallest_weight(const SparseMatrix& L, const std::vector<bool>& boundary = {}) {
  double w = 0.0;
  for (int k = 0; k < L.outerSize(); ++k)
    for (SparseMatrix::InnerIterator it(L, k); it; ++it) {
      if (it.row() == it.col()) continue;
      if (!boundary.empty() && boundary[it.row()] && boundary[it.col()]) continue;
      w = std::min(w, it.value());
    }
  return w;
}

}  // namespace

TEST_CASE("intrinsic Delaunay Laplacian: no negative weight, still exact on a flat domain's linear functions") {
  // A strongly sheared grid: every square's diagonal cuts it into an obtuse pair (negative cotan weights).
  Mesh m = test::make_flat_grid(8);
  for (Vec3& p : m.positions) p.x() += 1.5 * p.y();
  const std::vector<bool> boundary = boundary_vertices(m.num_vertices(), m.faces);
  REQUIRE(smallest_weight(cotan_laplacian(m.positions, m.faces), boundary) < -0.1);
  IntrinsicDelaunayReport report;
  const SparseMatrix L = intrinsic_delaunay_laplacian(m.positions, m.faces, &report);
  CHECK(report.complete);
  CHECK(report.flips > 0);
  CHECK(smallest_weight(L, boundary) >= -1e-12);
  CHECK((SparseMatrix(L.transpose()) - L).norm() < 1e-12);
  CHECK((L * Eigen::VectorXd::Ones(m.num_vertices())).norm() < 1e-10);
  // In the plane the intrinsic flips are real flips: linear precision holds at every interior vertex.
  Eigen::VectorXd f(m.num_vertices());
  for (int i = 0; i < m.num_vertices(); ++i) f[i] = 2.0 * m.positions[i].x() - 3.0 * m.positions[i].y() + 1.0;
  const Eigen::VectorXd Lf = L * f;
  for (int i = 0; i < m.num_vertices(); ++i)
    if (!boundary[i]) CHECK(std::abs(Lf[i]) < 1e-10);
}

TEST_CASE("intrinsic Delaunay Laplacian: the cotan Laplacian where the mesh is Delaunay; a cactus's weights made >= 0") {
  const Mesh sphere = make_icosphere(3);
  IntrinsicDelaunayReport report;
  const SparseMatrix L = intrinsic_delaunay_laplacian(sphere.positions, sphere.faces, &report);
  CHECK(report.flips == 0);
  CHECK((L - cotan_laplacian(sphere.positions, sphere.faces)).norm() < 1e-12);

  const Mesh cactus = make_capsule_cactus(8);
  REQUIRE(smallest_weight(cotan_laplacian(cactus.positions, cactus.faces)) < 0.0);
  const SparseMatrix Lc = intrinsic_delaunay_laplacian(cactus.positions, cactus.faces, &report);
  CHECK(report.complete);
  CHECK(report.flips > 0);
  CHECK(smallest_weight(Lc) >= -1e-12);
  CHECK((Lc * Eigen::VectorXd::Ones(cactus.num_vertices())).norm() < 1e-9);
  // Still negative semi-definite: -x^T L x is a sum of non-negative weights times squared differences.
  for (int c = 0; c < 3; ++c) {
    Eigen::VectorXd x(cactus.num_vertices());
    for (int i = 0; i < cactus.num_vertices(); ++i) x[i] = cactus.positions[i][c];
    CHECK(x.dot(Lc * x) <= 1e-12);
  }
}
