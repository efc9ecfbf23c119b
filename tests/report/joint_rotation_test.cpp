// joint_rotations against a closed form: a child turning by theta(t) about a fixed axis of its
// parent, while the parent itself tumbles, gives exactly |theta(t) - theta(0)|.
#include "report/joint_rotation.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace seatsim {
namespace joint_rotation_test {}  // file-local (a named namespace: the tests build as a unity build)
using namespace joint_rotation_test;
namespace joint_rotation_test {

void push_quaternion(ChannelColumns& ch, const std::string& seg, const std::vector<Eigen::Quaterniond>& q) {
  const char* parts[4] = {"_qw_1", "_qx_1", "_qy_1", "_qz_1"};
  for (int k = 0; k < 4; ++k) {
    ch.names.push_back(seg + parts[k]);
    std::vector<double> col;
    for (const auto& x : q) col.push_back(k == 0 ? x.w() : k == 1 ? x.x() : k == 2 ? x.y() : x.z());
    ch.columns.push_back(col);
  }
}

TEST(JointRotation, RotationAboutAFixedAxisOfTheParentIsRecovered) {
  const int n = 50;
  ChannelColumns ch;
  ch.names = {"time_s"};
  ch.columns.push_back({});
  std::vector<Eigen::Quaterniond> parent, child;
  const Eigen::Vector3d axis = Eigen::Vector3d(0.3, -0.5, 0.8).normalized();
  const Eigen::Vector3d tumble = Eigen::Vector3d(1.0, 2.0, -0.4).normalized();
  const double theta0 = 0.4;  // rad, initial joint angle (the posture): the plot starts at 0
  std::vector<double> expected;
  for (int i = 0; i < n; ++i) {
    const double t = 0.004 * i;
    ch.columns[0].push_back(t);
    const double theta = theta0 + 2.0 * std::sin(12.0 * t);  // swings up to +-2 rad from theta0
    const Eigen::Quaterniond qp(Eigen::AngleAxisd(5.0 * t, tumble));
    parent.push_back(qp);
    child.push_back(qp * Eigen::Quaterniond(Eigen::AngleAxisd(theta, axis)));
    double d = std::abs(theta - theta0);  // rotation angle of r0^-1 r(t), folded into [0, pi]
    d = std::fmod(d, 2 * std::numbers::pi);
    if (d > std::numbers::pi) d = 2 * std::numbers::pi - d;
    expected.push_back(d * 180.0 / std::numbers::pi);
  }
  push_quaternion(ch, "chest", parent);
  push_quaternion(ch, "head", child);
  const auto r = joint_rotations(ch, {{"neck", "chest", "head"}, {"elbow_l", "upper_arm_l", "forearm_l"}});
  ASSERT_EQ(r.size(), 1u) << "a joint whose segments have no quaternions is left out";
  EXPECT_EQ(r[0].joint, "neck");
  for (int i = 0; i < n; ++i) EXPECT_NEAR(r[0].angle[i], expected[i], 1e-6) << i;
}

TEST(JointRotation, NanQuaternionIsAGap) {
  ChannelColumns ch;
  ch.names = {"time_s"};
  ch.columns = {{0.0, 0.1}};
  const Eigen::Quaterniond id = Eigen::Quaterniond::Identity();
  push_quaternion(ch, "a", {id, id});
  push_quaternion(ch, "b", {id, Eigen::Quaterniond(NAN, NAN, NAN, NAN)});
  const auto r = joint_rotations(ch, {{"j", "a", "b"}});
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].angle[0], 0.0);
  EXPECT_TRUE(std::isnan(r[0].angle[1]));
}

}  // namespace
}  // namespace seatsim
