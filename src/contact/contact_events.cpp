#include "contact/contact_events.hpp"

#include <algorithm>

namespace seatsim {

namespace {
constexpr int kNoEvent = -1;
constexpr int kDroppedEvent = -2;  // in contact, but the log was full when the contact began
}  // namespace

void record_contact_event(const ContactModel& m, ContactState& s, std::size_t k, double t, const RigidMotion& aircraft) {
  const PairResult& r = s.results[k];
  int& open = s.open_event[k];
  if (!r.in_contact) {
    if (open >= 0) s.events[static_cast<std::size_t>(open)].end_time = t;
    open = kNoEvent;
    return;
  }
  if (open == kNoEvent) {
    if (s.events.size() < m.event_capacity) {
      ContactEvent e;
      e.surface = m.pairs[k].surface;
      e.plane = m.pairs[k].plane;
      e.start_time = t;
      e.impact_velocity = r.rate;
      e.impact_point = aircraft.rotation.transpose() * (r.contact_point - aircraft.position);
      s.events.push_back(e);  // within the reserved capacity: no allocation
      open = static_cast<int>(s.events.size()) - 1;
    } else {
      ++s.dropped_events;
      open = kDroppedEvent;
    }
  }
  if (open >= 0) {
    ContactEvent& e = s.events[static_cast<std::size_t>(open)];
    e.peak_force = std::max(e.peak_force, r.normal_force);
    e.peak_penetration = std::max(e.peak_penetration, r.penetration);
  }
}

}  // namespace seatsim
