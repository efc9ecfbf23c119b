#pragma once
// Small seat-structure models shared by the seat tests.
#include <string>

#include "seat/seat_model.hpp"

namespace seatsim::test {

// 6061-T6 aluminium, nominal handbook values (MIL-HDBK-5 style: E 68.9 GPa, ν 0.33, Fty 241 MPa,
// ρ 2700 kg/m³). Used only as plausible inputs; the tests' expected values follow from them.
inline Material aluminium() { return {68.9e9, 0.33, 241e6, 2700.0}; }

inline int add_node(SeatDescription& d, const Vec3& p, std::string name = {}) {
  d.nodes.push_back({std::move(name), p});
  return static_cast<int>(d.nodes.size()) - 1;
}

// Straight member from a to b in `segments` elements; returns the node indices along it.
inline std::vector<int> add_member(SeatDescription& d, int a, int b, int segments, int section, int material,
                                   const Vec3& orientation) {
  std::vector<int> chain{a};
  const Vec3 pa = d.nodes[a].position, pb = d.nodes[b].position;
  for (int i = 1; i < segments; ++i) chain.push_back(add_node(d, pa + (pb - pa) * (double(i) / segments)));
  chain.push_back(b);
  for (int i = 0; i < segments; ++i) d.beams.push_back({chain[i], chain[i + 1], section, material, orientation});
  return chain;
}

inline Support fixed_support(int node) { return {node, {true, true, true, true, true, true}}; }

}  // namespace seatsim::test
