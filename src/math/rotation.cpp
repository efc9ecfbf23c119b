#include "math/rotation.hpp"

#include <cmath>

namespace seatsim {

Mat3 rotation_x(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Mat3 r;
  r << 1, 0, 0, 0, c, -s, 0, s, c;
  return r;
}

Mat3 rotation_y(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Mat3 r;
  r << c, 0, s, 0, 1, 0, -s, 0, c;
  return r;
}

Mat3 rotation_z(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Mat3 r;
  r << c, -s, 0, s, c, 0, 0, 0, 1;
  return r;
}

Mat3 matrix_from_euler(const EulerAngles& e) {
  return rotation_z(e.yaw) * rotation_y(e.pitch) * rotation_x(e.roll);
}

EulerAngles euler_from_matrix(const Mat3& r) {
  // R = Rz Ry Rx gives R(2,0) = -sin(theta), R(2,1) = cos(theta) sin(phi),
  // R(2,2) = cos(theta) cos(phi), R(1,0) = sin(psi) cos(theta), R(0,0) = cos(psi) cos(theta).
  EulerAngles e;
  const double ct = std::hypot(r(0, 0), r(1, 0));
  e.pitch = std::atan2(-r(2, 0), ct);
  // Below ~1e-9 the cos(theta) factors carry no usable angle information: treat as gimbal lock.
  if (ct > 1e-9) {
    e.yaw = std::atan2(r(1, 0), r(0, 0));
    e.roll = std::atan2(r(2, 1), r(2, 2));
  } else {
    // theta = +-90 deg: R(0,1) = -sin(psi -+ phi) ... with roll = 0, R(1,1) = cos(psi), R(0,1) = -sin(psi).
    e.roll = 0.0;
    e.yaw = std::atan2(-r(0, 1), r(1, 1));
  }
  return e;
}

Quat quat_from_rotation_vector(const Vec3& phi) {
  const double angle = phi.norm();
  const double half = 0.5 * angle;
  // sin(x/2)/x by its Taylor series near 0 keeps the map smooth at the identity.
  const double k = angle < 1e-8 ? 0.5 - angle * angle / 48.0 : std::sin(half) / angle;
  return Quat(std::cos(half), k * phi.x(), k * phi.y(), k * phi.z());
}

Vec3 rotation_vector_from_quat(const Quat& qin) {
  // Use the hemisphere w >= 0 so the angle lies in [0, pi].
  Quat q = qin;
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  const Vec3 u = q.vec();
  const double s = u.norm();
  const double angle = 2.0 * std::atan2(s, q.w());
  const double k = s < 1e-12 ? 2.0 / std::max(q.w(), 1e-300) : angle / s;
  return k * u;
}

}  // namespace seatsim
