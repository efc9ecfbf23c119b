#include "seat/floor_deformation.hpp"

#include <Eigen/Geometry>
#include <stdexcept>
#include <string>

namespace seatsim {

Eigen::VectorXd compute_floor_deformation(const SeatModel& m, std::span<const FloorRotation> rotations,
                                          FloorTranslation translation) {
  const auto& d = m.description;
  Eigen::VectorXd u = Eigen::VectorXd::Zero(m.dof_count);
  std::vector<char> listed(d.nodes.size(), 0);
  for (const FloorRotation& rot : rotations) {
    if (rot.supports.empty()) continue;
    for (int n : rot.supports) {
      if (n < 0 || n >= static_cast<int>(d.nodes.size()) || m.support_of_node[static_cast<std::size_t>(n)] < 0)
        throw std::invalid_argument("floor deformation: node " + std::to_string(n) + " is not a support");
      if (listed[static_cast<std::size_t>(n)])
        throw std::invalid_argument("floor deformation: support node " + d.nodes[static_cast<std::size_t>(n)].name +
                                    " is listed twice (one fitting moves with one rail)");
      listed[static_cast<std::size_t>(n)] = 1;
    }
    const Vec3 axis = rot.axis.normalized();
    const Vec3 theta = rot.angle * axis;
    const Mat3 r_minus_i = Eigen::AngleAxisd(rot.angle, axis).toRotationMatrix() - Mat3::Identity();
    const Vec3& pivot = d.nodes[static_cast<std::size_t>(rot.supports.front())].position;
    for (int n : rot.supports) {
      const Support& sup = d.supports[static_cast<std::size_t>(m.support_of_node[static_cast<std::size_t>(n)])];
      const Vec3 r = d.nodes[static_cast<std::size_t>(n)].position - pivot;
      const Vec3 t = translation == FloorTranslation::exact ? Vec3(r_minus_i * r) : Vec3(theta.cross(r));
      for (int k = 0; k < 3; ++k) {
        if (sup.fixed[static_cast<std::size_t>(k)]) u(6 * n + k) = t(k);
        if (sup.fixed[static_cast<std::size_t>(k + 3)]) u(6 * n + 3 + k) = theta(k);
      }
    }
  }
  return u;
}

SupportRigidMotion fit_support_motion(const SeatModel& m, const Eigen::VectorXd& support_displacement) {
  const auto& d = m.description;
  SupportRigidMotion f;
  const double count = static_cast<double>(d.supports.size());
  for (const Support& s : d.supports) {
    f.center += d.nodes[static_cast<std::size_t>(s.node)].position;
    f.translation += support_displacement.segment<3>(6 * s.node);
  }
  f.center /= count;
  f.translation /= count;
  Mat3 a = Mat3::Zero();
  Vec3 b = Vec3::Zero();
  for (const Support& s : d.supports) {
    const Vec3 r = d.nodes[static_cast<std::size_t>(s.node)].position - f.center;
    a += r.squaredNorm() * Mat3::Identity() - r * r.transpose();
    b += r.cross(Vec3(support_displacement.segment<3>(6 * s.node)) - f.translation);
  }
  // Collinear supports leave the rotation about their line undetermined: regularised to zero.
  a += 1e-9 * (a.trace() + 1e-12) * Mat3::Identity();
  f.rotation = a.inverse() * b;
  return f;
}

double largest_deflection_from(const SeatModel& m, const SeatState& s, const SupportRigidMotion& rigid, int* node) {
  double largest = 0.0;
  int at = -1;
  for (int n = 0; n < static_cast<int>(m.description.nodes.size()); ++n) {
    const Vec3 r = m.description.nodes[static_cast<std::size_t>(n)].position - rigid.center;
    const double u = (node_translation(s, n) - rigid.translation - rigid.rotation.cross(r)).norm();
    if (u > largest) {
      largest = u;
      at = n;
    }
  }
  if (node) *node = at;
  return largest;
}

SeatUpdateStatus apply_floor_deformation(const SeatModel& m, SeatState& s, const Eigen::VectorXd& support_displacement) {
  const Eigen::VectorXd load = s.applied_load;
  return advance_seat_state(m, s, load, support_displacement, {0.0, 1.0});
}

}  // namespace seatsim
