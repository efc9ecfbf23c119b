#include "restraint/submarining.hpp"

#include <algorithm>

namespace seatsim {

double height_above_asis(const RestraintBodyMotion& pelvis, const Vec3& asis_point, const Vec3& x) {
  const Vec3 local = pelvis.rotation.transpose() * (x - pelvis.position);
  return local.z() - asis_point.z();
}

void update_submarining(SubmariningState& s, bool submarining, double margin, double time) {
  s.max_margin = std::max(s.max_margin, margin);
  if (submarining && !s.occurred) {
    s.occurred = true;
    s.time = time;
    s.margin_at_onset = margin;
  }
}

}  // namespace seatsim
