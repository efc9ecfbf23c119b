#pragma once
// World pose and velocities of a contact surface from its segment's motion (rigid attachment), in
// two parts: the centre (all the broad phase reads, for every surface) and the rest (rotation and
// velocities, only for the surfaces it keeps). One source for compute_surface_motions and the
// evaluation's own lazy motions, so that both give the same bits.
#include "contact/contact_model.hpp"
#include "contact/surface_plane.hpp"

namespace seatsim {

// z = R 0: component i is the sum of the signed zeros R(i,k) * 0, -0 only when all three are
// (IEEE 754, round to nearest), whatever the order of the sum. Exact for a finite R; a non-finite
// entry (a diverged state) makes its row NaN.
inline Vec3 rotated_zero(const Mat3& r) { return (r.col(0) * 0.0 + r.col(1) * 0.0) + r.col(2) * 0.0; }

// p + R o, bit for bit: with a zero offset R o is rotated_zero(R).
inline Vec3 surface_centre(const ContactSurface& s, const RigidMotion& seg) {
  const Mat3& r = seg.rotation;
  return seg.position + (s.zero_offset ? rotated_zero(r) : Vec3(r * s.offset));
}

// The rest of the surface's motion, its centre given (surface_centre of the same segment motion).
inline void complete_surface_motion(const ContactSurface& s, const RigidMotion& seg, const Vec3& centre,
                                    RigidMotion& out) {
  const Mat3& r = seg.rotation;
  out.position = centre;
  if (s.identity_orientation) {
    // (R I)(i,j) sums R(i,j) and two signed zeros R(i,k) * 0: R(i,j) unless it is zero, and then
    // -0 only when all of row i are; that is R(i,j) + z(i), bit for bit (every built-in surface).
    const Vec3 z = rotated_zero(r);
    out.rotation.col(0) = r.col(0) + z;
    out.rotation.col(1) = r.col(1) + z;
    out.rotation.col(2) = r.col(2) + z;
  } else {
    out.rotation = r * s.orientation;
  }
  out.velocity = point_velocity(seg, centre);
  out.angular_velocity = seg.angular_velocity;
}

}  // namespace seatsim
