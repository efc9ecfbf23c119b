#include "contact/surface_plane.hpp"

#include <algorithm>
#include <cmath>

namespace seatsim {

SurfaceShape make_ellipsoid(double a, double b, double c) { return {SurfaceKind::ellipsoid, Vec3(a, b, c)}; }
SurfaceShape make_sphere(double radius) { return {SurfaceKind::sphere, Vec3(radius, radius, radius)}; }
SurfaceShape make_cylinder(double radius, double half_length) {
  return {SurfaceKind::cylinder, Vec3(radius, radius, half_length)};
}

double bounding_radius(const SurfaceShape& s) {
  switch (s.kind) {
    case SurfaceKind::ellipsoid: return s.semi_axes.maxCoeff();
    case SurfaceKind::sphere: return s.semi_axes.x();
    case SurfaceKind::cylinder: return std::hypot(s.semi_axes.x(), s.semi_axes.z());
  }
  return 0.0;
}

Vec3 bounding_ellipsoid_axes2(const SurfaceShape& s) {
  const Vec3 a2 = s.semi_axes.cwiseProduct(s.semi_axes);
  switch (s.kind) {
    case SurfaceKind::ellipsoid: return a2;
    case SurfaceKind::sphere: return Vec3::Constant(a2.x());
    case SurfaceKind::cylinder: return 2.0 * Vec3(a2.x(), a2.x(), a2.z());  // the rim corner (r, L) lies on it
  }
  return Vec3::Zero();
}

Plane to_world(const Plane& p, const RigidMotion& f) {
  Plane w = p;
  w.point = f.position + f.rotation * p.point;
  w.normal = f.rotation * p.normal;
  w.axis_u = f.rotation * p.axis_u;
  w.axis_v = f.rotation * p.axis_v;
  return w;
}

double support_distance(const SurfaceShape& s, const Mat3& R, const Vec3& dir) {
  switch (s.kind) {
    case SurfaceKind::sphere: return s.semi_axes.x();
    case SurfaceKind::ellipsoid: return s.semi_axes.cwiseProduct(R.transpose() * dir).norm();  // |A R^T d|
    case SurfaceKind::cylinder: {
      const double de = dir.dot(R.col(2));
      return s.semi_axes.z() * std::abs(de) + s.semi_axes.x() * std::sqrt(std::max(0.0, 1.0 - de * de));
    }
  }
  return 0.0;
}

Vec3 support_point(const SurfaceShape& s, const Mat3& R, const Vec3& c, const Vec3& dir) {
  switch (s.kind) {
    case SurfaceKind::sphere: return c + s.semi_axes.x() * dir;
    case SurfaceKind::ellipsoid: {
      // x = c + R A^2 R^T d / sqrt(d^T R A^2 R^T d): the point where the outward normal is d.
      const Vec3 m = R.transpose() * dir;
      const Vec3 a2m = s.semi_axes.cwiseProduct(s.semi_axes).cwiseProduct(m);
      const double norm = std::sqrt(m.dot(a2m));
      return c + R * (a2m / norm);
    }
    case SurfaceKind::cylinder: {
      // Rim point: end cap towards d, then radius along the part of d normal to the axis. When d
      // is along the axis the whole cap is deepest: take its centre; when d is normal to the
      // axis a whole generator is: take its middle.
      const Vec3 e = R.col(2);
      const double de = dir.dot(e);
      Vec3 x = c;
      constexpr double kParallel = 1e-12;
      if (std::abs(de) > kParallel) x += std::copysign(s.semi_axes.z(), de) * e;
      const Vec3 radial = dir - de * e;
      const double rn = radial.norm();
      if (rn > kParallel) x += (s.semi_axes.x() / rn) * radial;
      return x;
    }
  }
  return c;
}

double penetration_depth(const SurfaceShape& s, const RigidMotion& body, const Plane& plane, Vec3* point) {
  const Vec3& n = plane.normal;
  const double height = n.dot(body.position - plane.point);
  const Mat3& R = body.rotation;
  switch (s.kind) {
    case SurfaceKind::sphere: {
      const double depth = s.semi_axes.x() - height;
      if (depth > 0.0) *point = body.position - s.semi_axes.x() * n;
      return depth;
    }
    case SurfaceKind::ellipsoid: {
      // h(-n) = |A R^T n|; the deepest point c - R A^2 R^T n / h (support point formula).
      const Vec3 m = R.transpose() * n;
      const Vec3 am = s.semi_axes.cwiseProduct(m);
      const double h = am.norm();
      const double depth = h - height;
      if (depth > 0.0) *point = body.position - R * (s.semi_axes.cwiseProduct(am) / h);
      return depth;
    }
    case SurfaceKind::cylinder: {
      const double depth = support_distance(s, R, -n) - height;
      if (depth > 0.0) *point = support_point(s, R, body.position, -n);
      return depth;
    }
  }
  return 0.0;
}

PlanePenetration compute_plane_penetration(const SurfaceShape& s, const RigidMotion& body, const Plane& plane,
                                           const RigidMotion& frame) {
  PlanePenetration r;
  const Vec3& n = plane.normal;
  r.surface_point = support_point(s, body.rotation, body.position, -n);
  const double distance = n.dot(r.surface_point - plane.point);
  r.depth = -distance;
  r.plane_point = r.surface_point - distance * n;
  // d(depth)/dt = -n . (v_surface - v_plane) at the deepest point: the support point slides
  // tangentially (envelope theorem) and the plane's own rotation drops out of the normal part.
  r.relative_velocity = point_velocity(body, r.surface_point) - point_velocity(frame, r.surface_point);
  r.rate = -n.dot(r.relative_velocity);
  if (plane.bounded) {
    const Vec3 in_plane = r.plane_point - plane.point;
    r.inside_bounds = std::abs(in_plane.dot(plane.axis_u)) <= plane.half_u &&
                      std::abs(in_plane.dot(plane.axis_v)) <= plane.half_v;
  }
  return r;
}

}  // namespace seatsim
