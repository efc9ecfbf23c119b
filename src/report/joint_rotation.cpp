#include "report/joint_rotation.hpp"

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <numbers>
#include <optional>

namespace seatsim {
namespace {

// The four quaternion columns of a segment, or nothing when one is absent.
std::optional<std::array<const std::vector<double>*, 4>> quaternion_columns(const ChannelColumns& ch,
                                                                            const std::string& seg) {
  std::array<const std::vector<double>*, 4> out{};
  const char* parts[4] = {"_qw_1", "_qx_1", "_qy_1", "_qz_1"};
  for (int k = 0; k < 4; ++k) {
    out[k] = nullptr;
    for (std::size_t c = 0; c < ch.names.size(); ++c) {
      if (ch.names[c] == seg + parts[k]) out[k] = &ch.columns[c];
    }
    if (!out[k]) return std::nullopt;
  }
  return out;
}

Eigen::Quaterniond at(const std::array<const std::vector<double>*, 4>& q, std::size_t i) {
  return Eigen::Quaterniond((*q[0])[i], (*q[1])[i], (*q[2])[i], (*q[3])[i]);
}

}  // namespace

std::vector<JointRotation> joint_rotations(const ChannelColumns& channels, const std::vector<JointLink>& joints) {
  std::vector<JointRotation> out;
  const std::size_t rows = channels.rows();
  for (const JointLink& j : joints) {
    const auto qp = quaternion_columns(channels, j.parent);
    const auto qc = quaternion_columns(channels, j.child);
    if (!qp || !qc || rows == 0) continue;
    JointRotation r{j.name, std::vector<double>(rows, std::nan(""))};
    const Eigen::Quaterniond r0 = (at(*qp, 0).conjugate() * at(*qc, 0)).normalized();
    if (!std::isfinite(r0.w())) continue;
    for (std::size_t i = 0; i < rows; ++i) {
      const Eigen::Quaterniond d = r0.conjugate() * (at(*qp, i).conjugate() * at(*qc, i));
      const double n = d.norm();
      if (!(n > 0.0) || !std::isfinite(n)) continue;
      r.angle[i] = 2.0 * std::acos(std::min(1.0, std::abs(d.w()) / n)) * 180.0 / std::numbers::pi;
    }
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace seatsim
