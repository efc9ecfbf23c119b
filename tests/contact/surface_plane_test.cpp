// Surface-plane geometry against a second method: brute-force sampling of the surface for random
// poses (depth and deepest point to the sampling tolerance), and the penetration rate against a
// central finite difference of the exact depth under rigid motion of surface and plane.
#include "contact/surface_plane.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace seatsim {
namespace surface_plane_test {}  // file-local (a named namespace: the tests build as a unity build)
using namespace surface_plane_test;
namespace surface_plane_test {

Mat3 random_rotation(std::mt19937& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  Quat q(g(rng), g(rng), g(rng), g(rng));
  return q.normalized().toRotationMatrix();
}
Vec3 random_unit(std::mt19937& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  return Vec3(g(rng), g(rng), g(rng)).normalized();
}

struct Sampled {
  double depth = -1e300;
  Vec3 point = Vec3::Zero();
};
void keep_deepest(Sampled& s, const Plane& p, const Vec3& x) {
  const double d = -p.normal.dot(x - p.point);
  if (d > s.depth) { s.depth = d; s.point = x; }
}

// Parametric grid over the ellipsoid (a sin t cos f, b sin t sin f, c cos t).
Sampled sample_ellipsoid(const Vec3& abc, const RigidMotion& m, const Plane& p, int n) {
  Sampled s;
  for (int i = 0; i <= n; ++i) {
    const double t = kPi * i / n;
    for (int j = 0; j < 2 * n; ++j) {
      const double f = kPi * j / n;
      const Vec3 local(abc.x() * std::sin(t) * std::cos(f), abc.y() * std::sin(t) * std::sin(f), abc.z() * std::cos(t));
      keep_deepest(s, p, m.position + m.rotation * local);
    }
  }
  return s;
}

// Lateral surface and both flat caps of a cylinder of radius r, half-length h along local z.
Sampled sample_cylinder(double r, double h, const RigidMotion& m, const Plane& p, int n) {
  Sampled s;
  for (int j = 0; j < 4 * n; ++j) {
    const double f = kPi * j / (2 * n);
    for (int i = 0; i <= n; ++i) {
      const double z = -h + 2.0 * h * i / n;
      keep_deepest(s, p, m.position + m.rotation * Vec3(r * std::cos(f), r * std::sin(f), z));
      const double rho = r * i / n;
      for (double zc : {-h, h}) keep_deepest(s, p, m.position + m.rotation * Vec3(rho * std::cos(f), rho * std::sin(f), zc));
    }
  }
  return s;
}

Plane random_plane(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-0.1, 0.1);
  Plane p;
  p.normal = random_unit(rng);
  p.point = Vec3(u(rng), u(rng), u(rng));
  return p;
}

TEST(SurfacePlane, EllipsoidDepthMatchesBruteForceSampling) {
  std::mt19937 rng(1234);
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  const Vec3 abc(0.125, 0.17, 0.23);  // data.md §4 chest ellipsoid, m
  const int n = 300;                  // grid step pi/300: depth error <= c (pi/300)^2 / 2 ~ 1.3e-5 m
  for (int k = 0; k < 20; ++k) {
    RigidMotion m;
    m.position = Vec3(u(rng), u(rng), u(rng));
    m.rotation = random_rotation(rng);
    const Plane p = random_plane(rng);
    const auto exact = compute_plane_penetration(make_ellipsoid(abc.x(), abc.y(), abc.z()), m, p, RigidMotion{});
    const auto brute = sample_ellipsoid(abc, m, p, n);
    EXPECT_GE(exact.depth, brute.depth - 1e-12);  // no sample is deeper than the exact support point
    EXPECT_NEAR(exact.depth, brute.depth, 2e-5);
    EXPECT_NEAR((exact.surface_point - brute.point).norm(), 0.0, 3e-3);  // ~ c * pi/300
    EXPECT_NEAR(p.normal.dot(exact.plane_point - p.point), 0.0, 1e-12);
    EXPECT_NEAR((exact.plane_point - exact.surface_point).dot(p.normal), exact.depth, 1e-12);
  }
}

TEST(SurfacePlane, CylinderDepthMatchesBruteForceSampling) {
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  const double r = 0.055, h = 0.12;
  const int n = 200;  // rim step pi/400: depth error <= r (pi/400)^2/2 ~ 1.7e-6 m
  for (int k = 0; k < 20; ++k) {
    RigidMotion m;
    m.position = Vec3(u(rng), u(rng), u(rng));
    m.rotation = random_rotation(rng);
    const Plane p = random_plane(rng);
    const auto exact = compute_plane_penetration(make_cylinder(r, h), m, p, RigidMotion{});
    const auto brute = sample_cylinder(r, h, m, p, n);
    EXPECT_GE(exact.depth, brute.depth - 1e-12);
    EXPECT_NEAR(exact.depth, brute.depth, 5e-6);
    EXPECT_NEAR((exact.surface_point - brute.point).norm(), 0.0, 2e-3);
  }
}

TEST(SurfacePlane, CylinderOnItsCapTouchesAtCapCentre) {
  // Axis along the plane normal: the whole cap is deepest, depth h - height (closed form).
  RigidMotion m;
  m.position = Vec3(0.3, -0.2, 0.10);
  const Plane p;  // z = 0, normal +z
  const auto r = compute_plane_penetration(make_cylinder(0.05, 0.12), m, p, RigidMotion{});
  EXPECT_DOUBLE_EQ(r.depth, 0.02);
  EXPECT_TRUE(r.surface_point.isApprox(Vec3(0.3, -0.2, -0.02)));
}

TEST(SurfacePlane, SphereDepthIsRadiusMinusHeight) {
  RigidMotion m;
  m.position = Vec3(0.0, 0.0, 0.04);
  Plane p;
  p.normal = Vec3(0.0, 0.0, 1.0);
  const auto r = compute_plane_penetration(make_sphere(0.05), m, p, RigidMotion{});
  EXPECT_DOUBLE_EQ(r.depth, 0.01);
  EXPECT_TRUE(r.plane_point.isApprox(Vec3::Zero()));
}

TEST(SurfacePlane, RateEqualsTimeDerivativeOfDepth) {
  // Second method: central difference of the exact depth as both bodies move rigidly.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const SurfaceShape& shape : {make_ellipsoid(0.1, 0.08, 0.115), make_cylinder(0.05, 0.15), make_sphere(0.06)}) {
    for (int k = 0; k < 10; ++k) {
      RigidMotion body, frame;
      body.position = 0.1 * Vec3(u(rng), u(rng), u(rng));
      body.rotation = random_rotation(rng);
      body.velocity = 3.0 * Vec3(u(rng), u(rng), u(rng));
      body.angular_velocity = 20.0 * Vec3(u(rng), u(rng), u(rng));
      frame.position = 0.1 * Vec3(u(rng), u(rng), u(rng));
      frame.rotation = random_rotation(rng);
      frame.velocity = 2.0 * Vec3(u(rng), u(rng), u(rng));
      frame.angular_velocity = 5.0 * Vec3(u(rng), u(rng), u(rng));
      Plane local;
      local.point = 0.05 * Vec3(u(rng), u(rng), u(rng));
      local.normal = random_unit(rng);
      auto depth_at = [&](double t) {
        auto advance = [t](const RigidMotion& m0) {
          RigidMotion m = m0;
          m.position = m0.position + t * m0.velocity;
          const double w = m0.angular_velocity.norm();
          if (w > 0.0) m.rotation = Eigen::AngleAxisd(w * t, m0.angular_velocity / w).toRotationMatrix() * m0.rotation;
          return m;
        };
        const RigidMotion f = advance(frame);
        return compute_plane_penetration(shape, advance(body), to_world(local, f), f).depth;
      };
      const double dt = 1e-6;
      const double fd = (depth_at(dt) - depth_at(-dt)) / (2.0 * dt);
      const auto r = compute_plane_penetration(shape, body, to_world(local, frame), frame);
      EXPECT_NEAR(r.rate, fd, 1e-5 * (1.0 + std::abs(fd)));
    }
  }
}

TEST(SurfacePlane, BoundedPlaneRejectsProjectionOutsideRectangle) {
  Plane p;
  p.bounded = true;
  p.half_u = 0.2;
  p.half_v = 0.1;
  RigidMotion m;
  m.position = Vec3(0.19, 0.05, 0.03);
  EXPECT_TRUE(compute_plane_penetration(make_sphere(0.05), m, p, RigidMotion{}).inside_bounds);
  m.position = Vec3(0.21, 0.05, 0.03);
  EXPECT_FALSE(compute_plane_penetration(make_sphere(0.05), m, p, RigidMotion{}).inside_bounds);
  m.position = Vec3(0.0, -0.11, 0.03);
  EXPECT_FALSE(compute_plane_penetration(make_sphere(0.05), m, p, RigidMotion{}).inside_bounds);
}

TEST(SurfacePlane, BoundingRadiusHoldsTheSurface) {
  EXPECT_DOUBLE_EQ(bounding_radius(make_ellipsoid(0.1, 0.3, 0.2)), 0.3);
  EXPECT_DOUBLE_EQ(bounding_radius(make_cylinder(0.03, 0.04)), 0.05);  // 3-4-5
  EXPECT_DOUBLE_EQ(bounding_radius(make_sphere(0.07)), 0.07);
}

}  // namespace
}  // namespace seatsim
