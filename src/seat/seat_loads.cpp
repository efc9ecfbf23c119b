#include "seat/seat_loads.hpp"

#include <algorithm>
#include <limits>
#include <vector>

namespace seatsim {

Eigen::VectorXd make_seat_load_vector(const SeatModel& m) { return Eigen::VectorXd::Zero(m.dof_count); }

void add_nodal_load(const SeatModel&, Eigen::VectorXd& loads, int node, const Vec3& force, const Vec3& moment) {
  loads.segment<3>(6 * node) += force;
  loads.segment<3>(6 * node + 3) += moment;
}

int distribute_pan_load(const SeatModel& m, const Vec3& point, const Vec3& force, Eigen::VectorXd& loads,
                        std::array<PanLoadShare, kPanLoadNodes>* shares) {
  const auto& d = m.description;
  // Ten nearest pan nodes by insertion into a fixed array (squared distances).
  constexpr int kKeep = kPanLoadNodes + 1;
  std::array<std::pair<double, int>, kKeep> near;
  near.fill({std::numeric_limits<double>::infinity(), -1});
  for (int n : d.pan_nodes) {
    const double r2 = (d.nodes[n].position - point).squaredNorm();
    if (r2 >= near[kKeep - 1].first) continue;
    int i = kKeep - 1;
    while (i > 0 && near[i - 1].first > r2) { near[i] = near[i - 1]; --i; }
    near[i] = {r2, n};
  }
  int count = 0;
  while (count < kPanLoadNodes && near[count].second >= 0) ++count;
  if (count == 0) return 0;
  double r2_outer = near[kKeep - 1].second >= 0 ? near[kKeep - 1].first : 2.25 * near[count - 1].first;
  if (!(r2_outer > 0.0)) r2_outer = 1.0;  // all nodes at the point: equal shares
  double weights[kPanLoadNodes];
  double total = 0.0;
  for (int i = 0; i < count; ++i) {
    weights[i] = std::max(0.0, 1.0 - near[i].first / r2_outer);
    total += weights[i];
  }
  if (!(total > 0.0)) {  // nine nodes equidistant with the tenth: equal shares
    for (int i = 0; i < count; ++i) weights[i] = 1.0;
    total = count;
  }
  for (int i = 0; i < count; ++i) {
    const double wgt = weights[i] / total;
    loads.segment<3>(6 * near[i].second) += wgt * force;
    if (shares) (*shares)[i] = {near[i].second, wgt};
  }
  if (shares)
    for (int i = count; i < kPanLoadNodes; ++i) (*shares)[i] = {};
  return count;
}

namespace {
void load_member(const SeatModel& m, const std::vector<int>& chain, const Vec3& point, const Vec3& force,
                 Eigen::VectorXd& loads) {
  const auto& nodes = m.description.nodes;
  if (chain.empty()) return;
  if (chain.size() == 1) { loads.segment<3>(6 * chain[0]) += force; return; }
  double best = std::numeric_limits<double>::infinity();
  std::size_t seg = 0;
  double t_best = 0.0;
  for (std::size_t i = 0; i + 1 < chain.size(); ++i) {
    const Vec3 a = nodes[chain[i]].position, b = nodes[chain[i + 1]].position;
    const Vec3 ab = b - a;
    const double t = std::clamp((point - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    const double dist = (a + t * ab - point).squaredNorm();
    if (dist < best) { best = dist; seg = i; t_best = t; }
  }
  loads.segment<3>(6 * chain[seg]) += (1.0 - t_best) * force;
  loads.segment<3>(6 * chain[seg + 1]) += t_best * force;
}
}  // namespace

void distribute_back_load(const SeatModel& m, const Vec3& point, const Vec3& force, Eigen::VectorXd& loads) {
  const auto& d = m.description;
  const bool left = !d.back_left_nodes.empty(), right = !d.back_right_nodes.empty();
  const double share = (left && right) ? 0.5 : 1.0;
  if (left) load_member(m, d.back_left_nodes, point, share * force, loads);
  if (right) load_member(m, d.back_right_nodes, point, share * force, loads);
}

}  // namespace seatsim
