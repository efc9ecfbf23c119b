// Euler angles in the paper's convention (Fig. 2) and the quaternion exponential map.
#include <gtest/gtest.h>

#include <cmath>

#include "math/rotation.hpp"

namespace seatsim {
namespace rotation_test {}  // file-local (a named namespace: the tests build as a unity build)
using namespace rotation_test;
namespace rotation_test {

TEST(EulerAngles, MatrixIsYawThenPitchThenRollAboutMovingAxes) {
  // Fig. 2: psi about Z, theta about y', phi about x'' -> R = Rz Ry Rx. Check against rotating
  // the axes step by step with Eigen's angle-axis about the moved axes.
  const EulerAngles e{0.7, -0.4, 1.1};
  const Mat3 r1 = Eigen::AngleAxisd(e.yaw, Vec3::UnitZ()).toRotationMatrix();
  const Vec3 y1 = r1 * Vec3::UnitY();
  const Mat3 r2 = Eigen::AngleAxisd(e.pitch, y1).toRotationMatrix() * r1;
  const Vec3 x2 = r2 * Vec3::UnitX();
  const Mat3 r3 = Eigen::AngleAxisd(e.roll, x2).toRotationMatrix() * r2;
  EXPECT_LT((matrix_from_euler(e) - r3).norm(), 1e-14);
}

TEST(EulerAngles, RoundTripRecoversAnglesIncludingNearNinetyDegreesPitch) {
  for (double pitch : {-1.5, -0.3, 0.0, 0.9, 1.5707, kPi / 2 - 1e-7, -kPi / 2 + 1e-7}) {
    const EulerAngles e{-2.0, pitch, 0.6};
    const EulerAngles back = euler_from_matrix(matrix_from_euler(e));
    // Away from the singularity each angle comes back; near it the matrix still does.
    EXPECT_LT((matrix_from_euler(back) - matrix_from_euler(e)).norm(), 1e-12) << pitch;
    EXPECT_NEAR(back.pitch, pitch, 1e-8) << pitch;
    if (std::abs(std::abs(pitch) - kPi / 2) > 1e-3) {
      EXPECT_NEAR(back.yaw, e.yaw, 1e-12);
      EXPECT_NEAR(back.roll, e.roll, 1e-12);
    }
  }
}

TEST(EulerAngles, GimbalLockAtPlusMinusNinetyDegreesKeepsTheRotation) {
  for (double pitch : {kPi / 2, -kPi / 2}) {
    const Mat3 r = matrix_from_euler({0.4, pitch, -0.9});
    const EulerAngles back = euler_from_matrix(r);
    EXPECT_NEAR(back.pitch, pitch, 1e-12);
    EXPECT_LT((matrix_from_euler(back) - r).norm(), 1e-12);
    // Only yaw - roll (pitch +90) or yaw + roll (pitch -90) is defined; roll is set to 0.
    EXPECT_NEAR(back.yaw, pitch > 0 ? 0.4 - (-0.9) : 0.4 + (-0.9), 1e-12);
  }
}

TEST(QuaternionMap, LogInvertsExpAndMatchesAngleAxis) {
  for (const Vec3& phi : {Vec3(0.3, -1.2, 2.0), Vec3(1e-10, 0, 0), Vec3(0, 3.1, 0), Vec3::Zero().eval()}) {
    const Quat q = quat_from_rotation_vector(phi);
    EXPECT_NEAR(q.norm(), 1.0, 1e-15);
    const double a = phi.norm();
    if (a > 0) {
      const Mat3 expected = Eigen::AngleAxisd(a, phi / a).toRotationMatrix();
      EXPECT_LT((q.toRotationMatrix() - expected).norm(), 1e-14);
    }
    EXPECT_LT((rotation_vector_from_quat(q) - phi).norm(), 1e-13);
  }
  // Both signs of a quaternion give the same (short) rotation vector.
  Quat q = quat_from_rotation_vector(Vec3(0.2, 0.1, -0.5));
  Quat nq(-q.w(), -q.x(), -q.y(), -q.z());
  EXPECT_LT((rotation_vector_from_quat(nq) - Vec3(0.2, 0.1, -0.5)).norm(), 1e-14);
}

}  // namespace
}  // namespace seatsim
