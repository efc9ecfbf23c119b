#include "contact/inflatable_restraint.hpp"

namespace seatsim {

int add_inflatable_restraint(ContactModel& m, const InflatableRestraint& bag, std::span<const int> surfaces) {
  // The trigger is the plane's activation time: before it the pairs are skipped entirely, so
  // their force-deflection states are still fresh when the bag appears.
  const int plane = add_plane(m, bag.name, bag.surface, bag.frame, bag.trigger_time);
  for (int s : surfaces) {
    ContactPair p;
    p.surface = s;
    p.plane = plane;
    p.curve = bag.curve;
    p.friction = bag.friction;
    p.application = bag.application;
    add_pair(m, p);
  }
  return plane;
}

}  // namespace seatsim
