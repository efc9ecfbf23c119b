#pragma once
// Contact event log: the paper records, for each impact between an occupant surface and the
// aircraft interior, the surface and plane indices and the relative velocity of impact; seatsim
// adds the point of impact, the peak force and penetration, and the end of the contact.
#include "contact/contact_model.hpp"

namespace seatsim {

// From state.results[pair] of an accepted step at time t (s): opens the pair's event at first
// contact, updates its peaks, closes it at separation. `aircraft` gives the axes of the impact
// point. Never allocates: past model.event_capacity, events are counted in state.dropped_events.
// Called for the pairs in ascending order (the order of the log); a pair out of contact with no
// open event is left as it is, so it may be skipped.
void record_contact_event(const ContactModel&, ContactState&, std::size_t pair, double time, const RigidMotion& aircraft);

}  // namespace seatsim
