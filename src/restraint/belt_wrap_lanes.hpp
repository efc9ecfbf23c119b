#pragma once
// The lane-by-lane form of belt_application that wrap_belts uses for its equal-tension
// application parameter, exposed for its test (belt_wrap_speed_test) only.
#include <array>

#include "restraint/belt_wrap.hpp"

namespace seatsim {

// belt_application(*paths[k], forces[k]) for four paths at once (one AVX instruction for four
// scalar ones, its branches as selects): each element bit for bit belt_application's. No allocation.
std::array<BeltArcParameter, 4> belt_application4(const std::array<const BeltPath*, 4>& paths,
                                                  const std::array<Vec3, 4>& forces);

}  // namespace seatsim
