#pragma once
// Spatial (6-D) vector helpers, Featherstone's notation: motion and force vectors are
// [angular; linear]. A joint transform is stored as (E, r): E rotates child axes to parent axes
// (joint_rotation), r is the child origin from the parent origin in parent axes (joint_offset).
#include "dynamics/occupant_data.hpp"

namespace seatsim::spatial {

// Motion vector from parent coordinates to child coordinates: [E^T w; E^T (v - r x w)].
inline Vec6 motion_to_child(const Mat3& e, const Vec3& r, const Vec6& m) {
  Vec6 out;
  const Vec3 w = m.head<3>();
  out.head<3>() = e.transpose() * w;
  out.tail<3>() = e.transpose() * (m.tail<3>() - r.cross(w));
  return out;
}

// Force vector from child coordinates to parent coordinates: [E n + r x (E f); E f].
inline Vec6 force_to_parent(const Mat3& e, const Vec3& r, const Vec6& f) {
  Vec6 out;
  const Vec3 fp = e * f.tail<3>();
  out.head<3>() = e * f.head<3>() + r.cross(fp);
  out.tail<3>() = fp;
  return out;
}

// Motion cross product v x m.
inline Vec6 cross_motion(const Vec6& v, const Vec6& m) {
  Vec6 out;
  const Vec3 w = v.head<3>(), u = v.tail<3>();
  out.head<3>() = w.cross(m.head<3>());
  out.tail<3>() = w.cross(m.tail<3>()) + u.cross(m.head<3>());
  return out;
}

// Force cross product v x* f.
inline Vec6 cross_force(const Vec6& v, const Vec6& f) {
  Vec6 out;
  const Vec3 w = v.head<3>(), u = v.tail<3>();
  out.head<3>() = w.cross(f.head<3>()) + u.cross(f.tail<3>());
  out.tail<3>() = w.cross(f.tail<3>());
  return out;
}

// Spatial inertia (mass m, first moment h = m c, rotational inertia ibar about the origin) times
// a motion vector: [ibar w + h x v; m v - h x w].
inline Vec6 inertia_times(double m, const Vec3& h, const Mat3& ibar, const Vec6& a) {
  Vec6 out;
  const Vec3 w = a.head<3>(), v = a.tail<3>();
  out.head<3>() = ibar * w + h.cross(v);
  out.tail<3>() = m * v - h.cross(w);
  return out;
}

}  // namespace seatsim::spatial
