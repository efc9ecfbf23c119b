#include "seat/frame_element.hpp"

#include <cmath>

namespace seatsim {

Matrix12 compute_frame_local_stiffness(const FrameElementProperties& p) {
  Matrix12 k = Matrix12::Zero();
  const double L = p.length, L2 = L * L, L3 = L2 * L;
  const double ea = p.youngs_modulus * p.area / L;
  const double gj = p.shear_modulus * p.torsion_constant / L;
  const double ez = p.youngs_modulus * p.second_moment_z, ey = p.youngs_modulus * p.second_moment_y;
  // Axial (0, 6) and torsion (3, 9).
  k(0, 0) = k(6, 6) = ea;   k(0, 6) = k(6, 0) = -ea;
  k(3, 3) = k(9, 9) = gj;   k(3, 9) = k(9, 3) = -gj;
  // Bending in the x–y plane: v (1, 7) and θz (5, 11), stiffness from Iz.
  {
    const int d[4] = {1, 5, 7, 11};
    const double m[4][4] = {{12 / L3, 6 / L2, -12 / L3, 6 / L2},
                            {6 / L2, 4 / L, -6 / L2, 2 / L},
                            {-12 / L3, -6 / L2, 12 / L3, -6 / L2},
                            {6 / L2, 2 / L, -6 / L2, 4 / L}};
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) k(d[i], d[j]) = ez * m[i][j];
  }
  // Bending in the x–z plane: w (2, 8) and θy (4, 10), stiffness from Iy. A positive θy turns
  // +x towards −z, hence the sign changes against the x–y plane.
  {
    const int d[4] = {2, 4, 8, 10};
    const double m[4][4] = {{12 / L3, -6 / L2, -12 / L3, -6 / L2},
                            {-6 / L2, 4 / L, 6 / L2, 2 / L},
                            {-12 / L3, 6 / L2, 12 / L3, 6 / L2},
                            {-6 / L2, 2 / L, 6 / L2, 4 / L}};
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) k(d[i], d[j]) = ey * m[i][j];
  }
  return k;
}

Mat3 compute_frame_local_axes(const Vec3& n1, const Vec3& n2, const Vec3& orientation, double principal_angle) {
  const Vec3 axis = n2 - n1;
  const double L = axis.norm();
  if (!(L > 0.0)) return Mat3::Zero();
  const Vec3 x = axis / L;
  const Vec3 yv = orientation - orientation.dot(x) * x;
  if (yv.norm() <= 1e-9 * orientation.norm() || orientation.norm() == 0.0) return Mat3::Zero();
  const Vec3 y0 = yv.normalized();
  const Vec3 z0 = x.cross(y0);
  const double c = std::cos(principal_angle), s = std::sin(principal_angle);
  Mat3 r;
  r.row(0) = x.transpose();
  r.row(1) = (c * y0 + s * z0).transpose();
  r.row(2) = (-s * y0 + c * z0).transpose();
  return r;
}

Matrix12 expand_frame_rotation(const Mat3& r) {
  Matrix12 t = Matrix12::Zero();
  for (int b = 0; b < 4; ++b) t.block<3, 3>(3 * b, 3 * b) = r;
  return t;
}

}  // namespace seatsim
