#pragma once
// Submarining: the lap belt riding up off the pelvis over the iliac crests into the abdomen
// (SOM-LA: the two-segment torso and sliding belts exist so that it can be simulated; 14 CFR
// xx.562(c): "the lap belt must remain on the pelvis", criteria.md §4.3).
//
// Criterion (docs/restraint.md §5): a loaded lap-belt section's point of application lies above
// the line through the anterior-superior iliac spine (ASIS) parallel to the pelvis y axis, i.e.
// its z coordinate in pelvis axes exceeds that of the ASIS point. The ASIS location is an
// assumption (RestraintModel::asis_point).
#include "math/types.hpp"
#include "restraint/belt_wrap.hpp"

namespace seatsim {

struct SubmariningState {
  bool occurred = false;  // latched at the first accepted step that met the criterion
  double time = 0.0;      // s, first time
  double margin_at_onset = 0.0;   // m, belt height above the ASIS line then (pelvis z)
  double max_margin = -1e9;       // m, largest height above the ASIS line seen while loaded
};

// Height (m, pelvis z axis) of world point x above the ASIS point given in pelvis axes.
double height_above_asis(const RestraintBodyMotion& pelvis, const Vec3& asis_point, const Vec3& x);

// Record the criterion at an accepted step (flag from the evaluation, margin in m, time s).
void update_submarining(SubmariningState& s, bool submarining, double margin, double time);

}  // namespace seatsim
