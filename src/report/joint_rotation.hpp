#pragma once
// Joint rotation from the initial posture, read off the channels a run writes (the same
// quantity the HTML report plots, web/src/plots.js): for a joint between segments p and c with
// unit quaternions q_p(t), q_c(t) (segment axes relative to aircraft axes, channels
// <seg>_qw_1 .. <seg>_qz_1), r(t) = q_p(t)^-1 q_c(t) is the child's orientation in the parent's
// axes and the plotted angle is the rotation of r(0)^-1 r(t): 2 acos |w|, whatever the axis.
#include <string>
#include <vector>

#include "report/channels_csv.hpp"

namespace seatsim {

struct JointRotation {
  std::string joint;          // model.json joints[].name
  std::vector<double> angle;  // per output row, deg in [0, 180]; NaN where a quaternion is NaN
};

// One entry per joint whose parent and child both have the four quaternion channels.
struct JointLink {
  std::string name, parent, child;
};
std::vector<JointRotation> joint_rotations(const ChannelColumns& channels, const std::vector<JointLink>& joints);

}  // namespace seatsim
