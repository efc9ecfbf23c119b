// Seat-pan membrane: patch test (in-plane and transverse) and the prestressed-membrane
// (Poisson) problem against its Fourier-series solution.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <vector>

#include "math/types.hpp"
#include "seat/membrane_element.hpp"
#include "seat/seat_analysis.hpp"
#include "seat/seat_loads.hpp"
#include "seat_test_models.hpp"

namespace seatsim {
namespace membrane_element_test {}  // file-local (a named namespace: the tests build as a unity build)
using namespace membrane_element_test;
namespace membrane_element_test {

// A distorted mesh of a unit square (4 boundary corners, 4 mid-edge nodes, 2 interior nodes at
// irregular places), lying in a tilted plane of 3D space so the element frames are not global.
struct PatchMesh {
  std::vector<Eigen::Vector2d> uv;      // in-plane coordinates
  std::vector<std::array<int, 3>> tris;
  std::vector<bool> boundary;
  Vec3 origin{0.1, -0.2, 0.3}, e1, e2, normal;
  Vec3 position(int i) const { return origin + uv[i].x() * e1 + uv[i].y() * e2; }
};

PatchMesh make_patch_mesh() {
  PatchMesh m;
  m.e1 = Vec3(1, 1, 0).normalized();
  m.e2 = Vec3(-1, 1, 1).normalized();
  m.e2 = (m.e2 - m.e2.dot(m.e1) * m.e1).normalized();
  m.normal = m.e1.cross(m.e2);
  m.uv = {{0, 0}, {0.5, 0}, {1, 0}, {1, 0.5}, {1, 1}, {0.5, 1}, {0, 1}, {0, 0.5}, {0.31, 0.42}, {0.68, 0.61}};
  m.boundary = {true, true, true, true, true, true, true, true, false, false};
  // Triangulation (counter-clockwise) around the two interior nodes 8, 9.
  m.tris = {{0, 1, 8}, {1, 9, 8}, {1, 2, 3}, {1, 3, 9}, {3, 4, 9}, {4, 5, 9}, {5, 8, 9}, {5, 6, 8}, {6, 7, 8}, {7, 0, 8}};
  return m;
}

TEST(Membrane, PatchTestReproducesConstantStrainOnDistortedMesh) {
  const PatchMesh mesh = make_patch_mesh();
  const MembraneProperties props{70e9, 0.3, 0.001};
  const int n = static_cast<int>(mesh.uv.size());
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(3 * n, 3 * n);
  for (const auto& t : mesh.tris) {
    const Matrix9 ke = compute_membrane_stiffness(mesh.position(t[0]), mesh.position(t[1]), mesh.position(t[2]), props);
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) k.block<3, 3>(3 * t[a], 3 * t[b]) += ke.block<3, 3>(3 * a, 3 * b);
  }
  // Linear in-plane field u = ε·(u,v) + rigid part.
  const double exx = 1.2e-3, eyy = -0.4e-3, gxy = 0.7e-3, rot = 2e-4;
  auto field = [&](const Eigen::Vector2d& p) {
    const double ux = exx * p.x() + (0.5 * gxy - rot) * p.y() + 1e-4;
    const double uy = (0.5 * gxy + rot) * p.x() + eyy * p.y() - 2e-4;
    return Vec3(ux * mesh.e1 + uy * mesh.e2);
  };
  // Boundary displacements prescribed; interior in-plane components a solved from
  // (Eᵀ K_ii E) a = −Eᵀ K_ib u_b, E = [e1 e2] at each interior node.
  std::vector<int> in, bd;
  for (int i = 0; i < n; ++i) (mesh.boundary[i] ? bd : in).push_back(i);
  Eigen::MatrixXd e = Eigen::MatrixXd::Zero(3 * n, 2 * in.size());
  for (std::size_t a = 0; a < in.size(); ++a) {
    e.block<3, 1>(3 * in[a], 2 * a) = mesh.e1;
    e.block<3, 1>(3 * in[a], 2 * a + 1) = mesh.e2;
  }
  Eigen::VectorXd ub = Eigen::VectorXd::Zero(3 * n);
  for (int i : bd) ub.segment<3>(3 * i) = field(mesh.uv[i]);
  const Eigen::MatrixXd kr = e.transpose() * k * e;
  const Eigen::VectorXd a = kr.ldlt().solve(-e.transpose() * k * ub);
  const Eigen::VectorXd u = ub + e * a;
  for (int i : in) EXPECT_NEAR((u.segment<3>(3 * i) - field(mesh.uv[i])).norm(), 0.0, 1e-15);
  // Every element shows the same strain, in its own axes rotated from (e1, e2): check invariants.
  for (const auto& t : mesh.tris) {
    Vector9 ue;
    for (int c = 0; c < 3; ++c) ue.segment<3>(3 * c) = u.segment<3>(3 * t[c]);
    const Eigen::Vector3d st = compute_membrane_strain(mesh.position(t[0]), mesh.position(t[1]), mesh.position(t[2]), ue);
    EXPECT_NEAR(st(0) + st(1), exx + eyy, 1e-15);  // trace
    EXPECT_NEAR(st(0) * st(1) - 0.25 * st(2) * st(2), exx * eyy - 0.25 * gxy * gxy, 1e-18);  // determinant
  }
}

TEST(Membrane, OutOfPlaneMotionIsStressFree) {
  // A rigid out-of-plane rotation and translation of a tilted triangle produce no in-plane force.
  const Vec3 p1(0.1, 0.0, 0.0), p2(0.5, 0.1, 0.1), p3(0.2, 0.4, 0.2);
  const Matrix9 k = compute_membrane_stiffness(p1, p2, p3, {70e9, 0.3, 0.001});
  const Vec3 n = membrane_normal(p1, p2, p3), axis = (p2 - p1).normalized();
  Vector9 u;
  const Vec3 p[3] = {p1, p2, p3};
  for (int i = 0; i < 3; ++i) u.segment<3>(3 * i) = 1e-3 * n + 1e-4 * axis.cross(p[i] - p1);
  EXPECT_LT((k * u).norm(), 1e-12 * k.norm() * u.norm());
}

// Centre deflection of a square membrane (side a, tension N0, pressure p), fixed edges:
// w(a/2, a/2) = (16 p a² / (π⁴ N0)) Σ_{m,n odd} (−1)^((m+n)/2 − 1) / (m n (m² + n²))
// (Navier double sine series of N0 ∇²w = −p; Timoshenko & Woinowsky-Krieger §30 form).
double membrane_centre_deflection(double p, double a, double n0) {
  double s = 0.0;
  for (int m = 1; m < 400; m += 2)
    for (int n = 1; n < 400; n += 2) s += ((((m + n) / 2 - 1) % 2) ? -1.0 : 1.0) / (double(m) * n * (m * m + n * n));
  return 16.0 * p * a * a / (kPi * kPi * kPi * kPi * n0) * s;
}

// Solve N0 L w = f on a structured triangulation with the CST Laplacian (edges held).
double solve_pressurised_membrane(int divisions, double p, double a, double n0) {
  const int nn = divisions + 1;
  auto pos = [&](int i, int j) { return Vec3(a * i / divisions, a * j / divisions, 0); };
  Eigen::MatrixXd l = Eigen::MatrixXd::Zero(nn * nn, nn * nn);
  Eigen::VectorXd f = Eigen::VectorXd::Zero(nn * nn);
  for (int j = 0; j < divisions; ++j)
    for (int i = 0; i < divisions; ++i) {
      const int n00 = j * nn + i, n10 = n00 + 1, n01 = n00 + nn, n11 = n01 + 1;
      // Alternate the diagonal so the mesh is symmetric about the centre.
      const std::array<std::array<int, 3>, 2> tris = ((i + j) % 2 == 0)
          ? std::array<std::array<int, 3>, 2>{{{n00, n10, n11}, {n00, n11, n01}}}
          : std::array<std::array<int, 3>, 2>{{{n00, n10, n01}, {n10, n11, n01}}};
      for (const auto& t : tris) {
        Vec3 x[3];
        for (int c = 0; c < 3; ++c) x[c] = pos(t[c] % nn, t[c] / nn);
        const Eigen::Matrix3d le = compute_membrane_laplacian(x[0], x[1], x[2]);
        for (int r = 0; r < 3; ++r) {
          f(t[r]) += p * membrane_area(x[0], x[1], x[2]) / 3.0;  // consistent load of a CST
          for (int c = 0; c < 3; ++c) l(t[r], t[c]) += n0 * le(r, c);
        }
      }
    }
  std::vector<int> in;
  for (int j = 1; j < divisions; ++j)
    for (int i = 1; i < divisions; ++i) in.push_back(j * nn + i);
  Eigen::MatrixXd lii(in.size(), in.size());
  Eigen::VectorXd fi(in.size());
  for (std::size_t r = 0; r < in.size(); ++r) {
    fi(r) = f(in[r]);
    for (std::size_t c = 0; c < in.size(); ++c) lii(r, c) = l(in[r], in[c]);
  }
  const Eigen::VectorXd w = lii.ldlt().solve(fi);
  const int centre = (nn / 2) * nn + nn / 2;
  for (std::size_t r = 0; r < in.size(); ++r)
    if (in[r] == centre) return w(r);
  return 0.0;
}

TEST(Membrane, TensionedMembraneLaplacianConvergesToSeriesSolution) {
  // The operator behind the pan's load transfer: N0 L w = f reproduces the Poisson solution.
  const double p = 2000.0, a = 0.4, n0 = 2.0e4;
  const double exact = membrane_centre_deflection(p, a, n0);
  const double w8 = solve_pressurised_membrane(8, p, a, n0), w16 = solve_pressurised_membrane(16, p, a, n0);
  // Linear triangles: error O(h²); Richardson extrapolation of the two meshes is much closer.
  EXPECT_NEAR(w16 / exact, 1.0, 0.03);
  EXPECT_LT(std::abs(w16 - exact), std::abs(w8 - exact));
  EXPECT_NEAR(((4.0 * w16 - w8) / 3.0) / exact, 1.0, 3e-3);
}

TEST(Membrane, LaplacianReproducesLinearFieldsOnDistortedMesh) {
  // Harmonic interpolation of a linear boundary field is that field (the transverse patch test
  // that makes the pan's load transfer preserve moments).
  const PatchMesh mesh = make_patch_mesh();
  const int n = static_cast<int>(mesh.uv.size());
  Eigen::MatrixXd l = Eigen::MatrixXd::Zero(n, n);
  for (const auto& t : mesh.tris) {
    const Eigen::Matrix3d le = compute_membrane_laplacian(mesh.position(t[0]), mesh.position(t[1]), mesh.position(t[2]));
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) l(t[r], t[c]) += le(r, c);
  }
  auto w = [](const Eigen::Vector2d& q) { return 3e-4 * q.x() - 1e-4 * q.y() + 5e-5; };
  // Interior nodes 8, 9.
  Eigen::Matrix2d lii;
  Eigen::Vector2d rhs = Eigen::Vector2d::Zero();
  for (int r = 0; r < 2; ++r) {
    for (int c = 0; c < 2; ++c) lii(r, c) = l(8 + r, 8 + c);
    for (int b = 0; b < 8; ++b) rhs(r) -= l(8 + r, b) * w(mesh.uv[b]);
  }
  const Eigen::Vector2d wi = lii.inverse() * rhs;
  EXPECT_NEAR(wi(0), w(mesh.uv[8]), 1e-16);
  EXPECT_NEAR(wi(1), w(mesh.uv[9]), 1e-16);
}

}  // namespace
}  // namespace seatsim
