#include "dynamics/segment_outputs.hpp"

namespace seatsim {

double total_mass(const OccupantModel& model) {
  double m = 0.0;
  for (const SegmentProperties& s : model.segments) m += s.mass;
  return m;
}

EulerAngles segment_euler_angles(const OccupantData& d, int segment, const Mat3& aircraft) {
  return euler_from_matrix(aircraft.transpose() * d.rotation[segment]);
}

Quat segment_quaternion(const OccupantData& d, int segment) { return Quat(d.rotation[segment]); }

double lumbar_compression(const OccupantData& d) {
  return d.reaction[index(Joint::kLumbar)].force.z();
}

NeckLoad upper_neck_load(const OccupantData& d) {
  // Reaction is neck-on-head; the head-on-neck load is its negative (Newton's third law).
  const JointReaction& r = d.reaction[index(Joint::kUpperNeck)];
  return NeckLoad{-r.force, -r.moment};
}

double femur_axial_compression(const OccupantData& d, bool left) {
  return d.reaction[index(left ? Joint::kHipL : Joint::kHipR)].force.x();
}

double kinetic_energy(const OccupantModel& model, const OccupantData& d) {
  double t = 0.0;
  for (int i = 0; i < kNumSegments; ++i) {
    const Vec3 w = d.body_velocity[i].head<3>();
    t += 0.5 * model.segments[i].mass * d.velocity[i].squaredNorm() +
         0.5 * w.dot(model.segments[i].inertia.cwiseProduct(w));
  }
  return t;
}

double potential_energy(const OccupantModel& model, const OccupantData& d, const Vec3& g) {
  double v = 0.0;
  for (int i = 0; i < kNumSegments; ++i) v -= model.segments[i].mass * g.dot(d.position[i]);
  return v;
}

Vec3 linear_momentum(const OccupantModel& model, const OccupantData& d) {
  Vec3 p = Vec3::Zero();
  for (int i = 0; i < kNumSegments; ++i) p += model.segments[i].mass * d.velocity[i];
  return p;
}

Vec3 angular_momentum(const OccupantModel& model, const OccupantData& d) {
  Vec3 h = Vec3::Zero();
  for (int i = 0; i < kNumSegments; ++i) {
    const Vec3 w = d.body_velocity[i].head<3>();
    h += model.segments[i].mass * d.position[i].cross(d.velocity[i]) +
         d.rotation[i] * model.segments[i].inertia.cwiseProduct(w);
  }
  return h;
}

Vec3 centre_of_mass(const OccupantModel& model, const OccupantData& d) {
  Vec3 c = Vec3::Zero();
  double m = 0.0;
  for (int i = 0; i < kNumSegments; ++i) {
    c += model.segments[i].mass * d.position[i];
    m += model.segments[i].mass;
  }
  return c / m;
}

}  // namespace seatsim
