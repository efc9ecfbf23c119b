#pragma once
// Geometry of a belt strand wrapped over a torso ellipsoid (Laananen, SOM-LA, "External Forces",
// Fig. 5: belt loads are carried by ellipsoidal surfaces fixed to the upper and lower torso).
//
// The strand runs from an end point P (an anchor) to an end point Q (an anchor or the buckle).
// Its path is taken in the plane through P, Q and the current contact point C (the belt's
// position on the body, a state): straight from P to the tangent ("lift-off") point on the cut
// ellipse, along the ellipse arc, straight to Q. This is the planar approximation the brief allows
// in place of a geodesic; docs/restraint.md §2 gives the construction and its limits.
// World (inertial) frame, SI units (m, rad).
#include <array>

#include "math/types.hpp"

namespace seatsim {

// An ellipsoid fixed to a torso segment; its axes are the segment's principal axes.
struct BeltEllipsoid {
  Vec3 center = Vec3::Zero();     // segment frame, m, from the segment mass centre
  Vec3 semi_axes = Vec3::Ones();  // (x, y, z) semi-axes, m, all > 0
};

// Pose and velocity of a torso segment as the occupant module knows it.
struct RestraintBodyMotion {
  Vec3 position = Vec3::Zero();          // mass-centre position, world, m
  Mat3 rotation = Mat3::Identity();      // segment axes -> world (columns are x_n, y_n, z_n)
  Vec3 velocity = Vec3::Zero();          // mass-centre velocity, world, m/s
  Vec3 angular_velocity = Vec3::Zero();  // world, rad/s
};

// The planar wrapped path of one strand. When `wrapped` is false the strand is straight from
// P to Q and loads no body; the arc fields are then meaningless.
struct BeltPath {
  bool wrapped = false;
  double length = 0.0;       // m, whole path P -> Q
  double length_p = 0.0;     // m, P -> application point along the path (capstan side P)
  double straight_p = 0.0;   // m, straight part P -> lift_p
  double straight_q = 0.0;   // m, straight part lift_q -> Q
  double wrap_angle = 0.0;   // rad, turning of the belt direction over the arc (capstan angle)
  Vec3 lift_p = Vec3::Zero();  // world, where the belt leaves the surface towards P
  Vec3 lift_q = Vec3::Zero();  // world, where the belt leaves the surface towards Q
  Vec3 dir_p = Vec3::Zero();   // unit, world: belt direction at lift_p pointing to P (pull of side P on the arc)
  Vec3 dir_q = Vec3::Zero();   // unit, world: belt direction at lift_q pointing to Q
  Vec3 application_point = Vec3::Zero();  // world, point of the arc whose in-plane normal is along dir_p + dir_q
  Vec3 normal = Vec3::Zero();             // unit outward surface normal there, world
  // Cut ellipse X(psi) = origin + rho (-cos(psi) u + sin(psi) v), psi in [psi_p, psi_q] on the arc.
  Vec3 origin = Vec3::Zero();  // world, m
  Vec3 u = Vec3::Zero();       // world, m (conjugate semi-diameter direction, scaled by semi-axes)
  Vec3 v = Vec3::Zero();       // world, m
  double rho = 0.0;            // radius of the cut circle in the unit-sphere image, -
  // The cut circle in the unit-sphere image x' = S^-1 R^T (x - c) (segment axes, dimensionless):
  // x'(psi) = cut_center + rho (-cos(psi) cut_u + sin(psi) cut_v). x' is also the outward normal
  // there in that image (belt_arc_normal).
  Vec3 cut_center = Vec3::Zero();
  Vec3 cut_u = Vec3::Zero();
  Vec3 cut_v = Vec3::Zero();
  double psi_p = 0.0;          // rad, lift-off parameter on the P side
  double psi_q = 0.0;          // rad, lift-off parameter on the Q side (> psi_p when wrapped)
  double psi_application = 0.0;  // rad
  // cos and sin of psi_p, psi_q and psi_application: the points are built from these (found
  // algebraically, docs/restraint.md §2 "speed"), so no trigonometric call is needed for them.
  double cos_p = 1.0, sin_p = 0.0;
  double cos_q = 1.0, sin_q = 0.0;
  double cos_application = 1.0, sin_application = 0.0;
};

// A parameter on the cut ellipse with its cosine and sine.
struct BeltArcParameter {
  double psi = 0.0;  // rad
  double c = 1.0;    // cos(psi)
  double s = 0.0;    // sin(psi)
};

// World centre of the ellipsoid for a segment pose.
Vec3 ellipsoid_center_world(const BeltEllipsoid& e, const RestraintBodyMotion& body);

// Wraps the strand P -> Q over the ellipsoid in the plane through P, Q and point C (world; C
// marks the side of the line PQ the belt lies on). Pure, no allocation. application_geometry
// false: application_point and normal are left unset (the straight-strand midpoint and zero; the
// parameter and its cos and sin are set), for a caller that applies unequal tensions.
BeltPath wrap_belt(const BeltEllipsoid& e, const RestraintBodyMotion& body, const Vec3& p, const Vec3& q,
                   const Vec3& c, bool application_geometry = true);

// wrap_belt's arguments for one strand (by address: the caller's vectors are not copied).
struct BeltStrandEnds {
  const Vec3* p;
  const Vec3* q;
  const Vec3* c;
  bool application_geometry;
};
// wrap_belt of two strands over the same ellipsoid and body motion (the lap halves on the pelvis)
// in one two-lane pass: element k is wrap_belt(e, body, *s_k.p, *s_k.q, *s_k.c, s_k.application_geometry)
// bit for bit (belt_wrap_speed_test). Returned by value (built in the caller's object, not
// cleared and overwritten). No allocation.
std::array<BeltPath, 2> wrap_belt_pair(const BeltEllipsoid& e, const RestraintBodyMotion& body,
                                       const BeltStrandEnds& s0, const BeltStrandEnds& s1);

// wrap_belt's arguments for a strand over its own ellipsoid and body motion (by address).
struct BeltStrand {
  const BeltEllipsoid* e;
  const RestraintBodyMotion* body;
  const Vec3* p;
  const Vec3* q;
  const Vec3* c;
  bool application_geometry;
};
// wrap_belt of up to four strands, each over its own ellipsoid and body motion (the lap halves on
// the pelvis and the shoulder strap(s) on the chest), in one four-lane pass (one AVX instruction
// for four scalar ones): element k < count (1 <= count <= 4) is wrap_belt(*s_k.e, *s_k.body,
// *s_k.p, *s_k.q, *s_k.c, s_k.application_geometry) bit for bit (belt_wrap_speed_test); elements
// from count on are default BeltPaths. A strand that does not wrap is redone by wrap_belt alone.
// No allocation.
std::array<BeltPath, 4> wrap_belts(const std::array<BeltStrand, 4>& strands, int count);

// Wraps in the plane containing P, Q and the direction `side` (world, need not be unit or
// orthogonal to PQ) on the side `side` points to.
BeltPath wrap_belt_toward(const BeltEllipsoid& e, const RestraintBodyMotion& body, const Vec3& p, const Vec3& q,
                          const Vec3& side);

// Point X(psi) and forward tangent dX/dpsi of the cut ellipse, world.
Vec3 belt_arc_point(const BeltPath& path, double psi);
Vec3 belt_arc_point(const BeltPath& path, const BeltArcParameter& a);  // from cos, sin: no trigonometry
Vec3 belt_arc_tangent(const BeltPath& path, double psi);
// Arc length of the cut ellipse between psi_a <= psi_b (composite 4-point Gauss-Legendre), m.
double belt_arc_length(const BeltPath& path, double psi_a, double psi_b);
// Parameter on the arc (clamped to [psi_p, psi_q]) where the in-plane normal is opposite to
// `force` (the force the belt puts on the body): the paper's point of application.
double belt_application_parameter(const BeltPath& path, const Vec3& force);
// The same parameter with its cosine and sine (one atan2, no other trigonometric call).
BeltArcParameter belt_application(const BeltPath& path, const Vec3& force);
// The point belt_arc_point(path, belt_application(path, force)), from cosines and sines alone (no
// atan2: the clamp to the arc by cross products; equal to round-off, belt_wrap_speed_test).
Vec3 belt_application_point(const BeltPath& path, const Vec3& force);
// cos and sin of belt_application's parameter, found without atan2 (psi is left 0): the root on
// the side where the belt pushes into the body, clamped to the arc by cross products.
BeltArcParameter belt_application_direction(const BeltPath& path, const Vec3& force);
// Outward unit surface normal at the arc point with the given cos and sin, from the cut circle's
// unit-sphere image (the ellipsoid_normal of that point, to round-off, without mapping it back).
Vec3 belt_arc_normal(const BeltEllipsoid& e, const RestraintBodyMotion& body, const BeltPath& path,
                     const BeltArcParameter& a);
// An arc point and the outward unit surface normal there.
struct BeltArcGeometry {
  Vec3 point;
  Vec3 normal;
};
// {belt_arc_point(path, a), belt_arc_normal(e, body, path, a)} in one call (the same operations).
BeltArcGeometry belt_arc_geometry(const BeltEllipsoid& e, const RestraintBodyMotion& body, const BeltPath& path,
                                  const BeltArcParameter& a);
// belt_arc_geometry at belt_application_direction(path, force), in one call (the same operations).
BeltArcGeometry belt_application_geometry(const BeltEllipsoid& e, const RestraintBodyMotion& body,
                                          const BeltPath& path, const Vec3& force);
// Outward unit surface normal of the ellipsoid at world point x (x on or near the surface).
Vec3 ellipsoid_normal(const BeltEllipsoid& e, const RestraintBodyMotion& body, const Vec3& x);
// Level-set value |S^-1 R^T (x - c)| - 1 (< 0 inside) and its world gradient.
double ellipsoid_level(const BeltEllipsoid& e, const RestraintBodyMotion& body, const Vec3& x, Vec3* gradient);
// sin and cos of a small angle, |x| <= pi/8 (the arc-length rule's half panels and node offsets),
// by their Taylor series to x^13 and x^14: the first terms left out, x^15/15! and x^16/16!, are
// below 2e-18 relative there, under the rounding of the result (belt_wrap_speed_test checks it
// against std::sin/std::cos). A tenth of the cost of a libm sincos call.
void belt_small_angle_sincos(double x, double* sn, double* cs);
// atan2(y, x) by Cephes' rational approximation (Moshier), within about 2 ulp of libm's (checked
// in belt_wrap_speed_test), a third of its cost here; the wrap's angles use it.
double belt_atan2(double y, double x);
// belt_atan2 of (y0, x0) and (y1, x1) at once, as the wrap takes its angles (two SSE2 lanes): each
// result bit for bit belt_atan2's (belt_wrap_speed_test).
std::array<double, 2> belt_atan2_pair(double y0, double x0, double y1, double x1);
// Velocity of the material point of the segment at world point x, m/s.
Vec3 body_point_velocity(const RestraintBodyMotion& body, const Vec3& x);

}  // namespace seatsim
