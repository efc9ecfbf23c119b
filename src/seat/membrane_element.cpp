#include "seat/membrane_element.hpp"

namespace seatsim {
namespace {

// Element frame (rows e1, e2, n) and node coordinates in it; false if degenerate.
struct TriangleFrame {
  Mat3 axes;             // rows: e1, e2, normal (global components)
  double x[3], y[3];     // local in-plane coordinates of the nodes, m
  double area;           // m^2
};

bool make_frame(const Vec3& p1, const Vec3& p2, const Vec3& p3, TriangleFrame& f) {
  const Vec3 a = p2 - p1, b = p3 - p1;
  const Vec3 n = a.cross(b);
  const double twice_area = n.norm();
  if (!(twice_area > 1e-14 * a.squaredNorm()) || a.norm() == 0.0) return false;
  const Vec3 e1 = a.normalized(), nn = n / twice_area, e2 = nn.cross(e1);
  f.axes.row(0) = e1.transpose();
  f.axes.row(1) = e2.transpose();
  f.axes.row(2) = nn.transpose();
  const Vec3 p[3] = {p1, p2, p3};
  for (int i = 0; i < 3; ++i) { f.x[i] = e1.dot(p[i] - p1); f.y[i] = e2.dot(p[i] - p1); }
  f.area = 0.5 * twice_area;
  return true;
}

// Shape-function gradients of the CST: dN_i/dx = b_i / 2A, dN_i/dy = c_i / 2A.
void gradients(const TriangleFrame& f, double b[3], double c[3]) {
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    b[i] = (f.y[j] - f.y[k]) / (2.0 * f.area);
    c[i] = (f.x[k] - f.x[j]) / (2.0 * f.area);
  }
}

}  // namespace

Vec3 membrane_normal(const Vec3& p1, const Vec3& p2, const Vec3& p3) { return (p2 - p1).cross(p3 - p1).normalized(); }
double membrane_area(const Vec3& p1, const Vec3& p2, const Vec3& p3) { return 0.5 * (p2 - p1).cross(p3 - p1).norm(); }

Matrix9 compute_membrane_stiffness(const Vec3& p1, const Vec3& p2, const Vec3& p3, const MembraneProperties& m) {
  Matrix9 k = Matrix9::Zero();
  TriangleFrame f;
  if (!make_frame(p1, p2, p3, f)) return k;
  double b[3], c[3];
  gradients(f, b, c);
  // B (3 x 6) on local in-plane DOFs [ux1 uy1 ux2 uy2 ux3 uy3].
  Eigen::Matrix<double, 3, 6> B = Eigen::Matrix<double, 3, 6>::Zero();
  for (int i = 0; i < 3; ++i) {
    B(0, 2 * i) = b[i];
    B(1, 2 * i + 1) = c[i];
    B(2, 2 * i) = c[i];
    B(2, 2 * i + 1) = b[i];
  }
  const double nu = m.poisson_ratio;
  Eigen::Matrix3d D;
  D << 1.0, nu, 0.0, nu, 1.0, 0.0, 0.0, 0.0, 0.5 * (1.0 - nu);
  D *= m.youngs_modulus / (1.0 - nu * nu);  // plane stress
  const Eigen::Matrix<double, 6, 6> kin = m.thickness * f.area * B.transpose() * D * B;
  // Local (ux, uy, w) of node i = axes * u_global(i); no stiffness on w.
  Eigen::Matrix<double, 9, 9> L = Eigen::Matrix<double, 9, 9>::Zero();
  for (int i = 0; i < 3; ++i) L.block<3, 3>(3 * i, 3 * i) = f.axes;
  Eigen::Matrix<double, 9, 9> kl = Eigen::Matrix<double, 9, 9>::Zero();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      kl.block<2, 2>(3 * i, 3 * j) = kin.block<2, 2>(2 * i, 2 * j);
    }
  k = L.transpose() * kl * L;
  return k;
}

Eigen::Matrix3d compute_membrane_laplacian(const Vec3& p1, const Vec3& p2, const Vec3& p3) {
  Eigen::Matrix3d l = Eigen::Matrix3d::Zero();
  TriangleFrame f;
  if (!make_frame(p1, p2, p3, f)) return l;
  double b[3], c[3];
  gradients(f, b, c);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) l(i, j) = f.area * (b[i] * b[j] + c[i] * c[j]);
  return l;
}

Eigen::Vector3d compute_membrane_strain(const Vec3& p1, const Vec3& p2, const Vec3& p3, const Vector9& u) {
  TriangleFrame f;
  if (!make_frame(p1, p2, p3, f)) return Eigen::Vector3d::Zero();
  double b[3], c[3];
  gradients(f, b, c);
  Eigen::Vector3d e = Eigen::Vector3d::Zero();
  for (int i = 0; i < 3; ++i) {
    const double ux = f.axes.row(0).dot(u.segment<3>(3 * i)), uy = f.axes.row(1).dot(u.segment<3>(3 * i));
    e(0) += b[i] * ux;
    e(1) += c[i] * uy;
    e(2) += c[i] * ux + b[i] * uy;
  }
  return e;
}

}  // namespace seatsim
