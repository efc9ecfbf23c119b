#pragma once
// A force and a moment acting on one segment: the currency in which contacts and belts hand their
// loads to the occupant's equations of motion (generalised forces {Q} of Eq. (2)).
#include "math/types.hpp"

namespace seatsim {

struct SegmentWrench {
  Vec3 force = Vec3::Zero();   // N, world (inertial) axes
  Vec3 moment = Vec3::Zero();  // N m, about the segment mass centre, world (inertial) axes
};

}  // namespace seatsim
