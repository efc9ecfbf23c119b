#pragma once
// Inflatable restraint (the paper's "optional inflatable restraint", External Forces): a plane
// fixed to the aircraft, absent until its trigger time, then acting like a cushion with its own
// force-deflection characteristic on every body surface it meets.
#include <span>
#include <string>

#include "contact/contact_model.hpp"

namespace seatsim {

struct InflatableRestraint {
  std::string name = "airbag";
  Plane surface;                         // deployed bag face in the carrying frame's axes (bounded or not)
  int frame = 0;                         // 0 = aircraft
  double trigger_time = 0.0;             // s: no contact before it
  ForceDeflectionCurve curve{};          // bag force-deflection (Fig. 4, Eq. (3))
  FrictionModel friction;                // fabric on the occupant
  ForceApplication application = ForceApplication::contact_point;
};

// Adds the bag's plane and one pair per listed surface; returns the plane index.
int add_inflatable_restraint(ContactModel&, const InflatableRestraint&, std::span<const int> surfaces);

}  // namespace seatsim
