#pragma once
// Penetration of a body contact surface (ellipsoid, sphere, finite cylinder) into a plane:
// exact depth, deepest point, and penetration rate under rigid motion of both. The paper's
// "External Forces": the penetration of a rigid surface fixed to a segment into a cushion, the
// floor or a cabin plane is the deformation fed to the Fig. 4 element. World (inertial) frame, SI.
#include <cstdint>

#include "math/types.hpp"

namespace seatsim {

enum class SurfaceKind : std::uint8_t { ellipsoid, sphere, cylinder };

// Shape in the surface's own axes. ellipsoid: semi-axes a, b, c along local x, y, z;
// sphere: radius in semi_axes.x(); cylinder: radius in semi_axes.x(), half-length in
// semi_axes.z(), axis along local z, flat end caps. m.
struct SurfaceShape {
  SurfaceKind kind = SurfaceKind::sphere;
  Vec3 semi_axes = Vec3::Zero();
};
SurfaceShape make_ellipsoid(double a, double b, double c);
SurfaceShape make_sphere(double radius);
SurfaceShape make_cylinder(double radius, double half_length);
// Radius of the smallest sphere about the centre that holds the surface (cheap rejection), m.
double bounding_radius(const SurfaceShape&);
// Squared semi-axes w (surface axes, m^2) of an ellipsoid about the centre that holds the surface:
// the surface itself for an ellipsoid or sphere; for a cylinder of radius r and half-length L the
// ellipsoid of semi-axes sqrt(2) r, sqrt(2) r, sqrt(2) L (on the cylinder rho^2/2r^2 + z^2/2L^2 <= 1).
// Its support sqrt(d' R diag(w) R' d) bounds support_distance(d) from above, exactly for
// ellipsoids and spheres: the broad phase of the all-pairs evaluation, without a square root.
Vec3 bounding_ellipsoid_axes2(const SurfaceShape&);

// Rigid motion of a body or of a plane's carrying frame, world frame: origin (m), rotation
// local->world, velocity of the origin (m/s), angular velocity (rad/s, world axes).
struct RigidMotion {
  Vec3 position = Vec3::Zero();
  Mat3 rotation = Mat3::Identity();
  Vec3 velocity = Vec3::Zero();
  Vec3 angular_velocity = Vec3::Zero();
};
// Velocity of the material point of the moving frame that is at world point x, m/s.
inline Vec3 point_velocity(const RigidMotion& m, const Vec3& x) {
  return m.velocity + m.angular_velocity.cross(x - m.position);
}

// A plane: a point, the unit outward normal (pointing out of the cushion/wall, towards the
// occupant), and optionally a rectangle (two unit in-plane axes with half-extents) outside which
// there is no contact. Expressed in whatever frame carries it (see to_world).
struct Plane {
  Vec3 point = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();
  Vec3 axis_u = Vec3::UnitX();
  Vec3 axis_v = Vec3::UnitY();
  double half_u = 0.0;  // m, used when bounded
  double half_v = 0.0;  // m
  bool bounded = false;
};
// The plane given in a carrying frame, expressed in the world frame.
Plane to_world(const Plane& local, const RigidMotion& frame);

// Support distance h(d) = max over the surface of d.(x - centre) for a unit world direction d:
// the exact depth of the surface below a plane of normal n is h(-n) - n.(centre - point). m.
double support_distance(const SurfaceShape&, const Mat3& rotation, const Vec3& dir);

// Support point: the point of the surface farthest along the unit world direction `dir`.
Vec3 support_point(const SurfaceShape&, const Mat3& rotation, const Vec3& centre, const Vec3& dir);

struct PlanePenetration {
  double depth = 0.0;                      // m, > 0 when the surface crosses the plane
  double rate = 0.0;                       // m/s, d(depth)/dt
  Vec3 surface_point = Vec3::Zero();       // deepest point of the surface, world, m
  Vec3 plane_point = Vec3::Zero();         // its projection on the plane, world, m
  Vec3 relative_velocity = Vec3::Zero();   // surface material minus plane material at surface_point, m/s
  bool inside_bounds = true;               // projection inside the rectangle (always true if unbounded)
};

// Depth of the surface below the world plane and, if > 0, its deepest point (written to *point);
// the fast path of compute_plane_penetration for the all-pairs loop. m.
double penetration_depth(const SurfaceShape&, const RigidMotion& body, const Plane& plane, Vec3* point);

// Exact signed depth, deepest point and rate for a surface with world pose/velocities `body`
// (position = surface centre) against the world plane `plane` carried by `frame`.
PlanePenetration compute_plane_penetration(const SurfaceShape&, const RigidMotion& body, const Plane& plane,
                                           const RigidMotion& frame);

}  // namespace seatsim
