#pragma once
// Motion of the aircraft (or sled) axes in the inertial frame: the six acceleration components
// (paper, "Crash conditions") integrated to velocity, attitude and displacement.
#include <array>
#include <vector>

#include "crash/pulse.hpp"
#include "math/table.hpp"
#include "math/types.hpp"

namespace seatsim {

// Inertial frame: Z up, gravity along -Z. Aircraft axes: x forward, y left, z up; at t = 0 their
// origin is the inertial origin and their attitude is `initial_attitude`.
struct CrashModel {
  Pulse pulse;
  std::array<Table, 3> linear_tables;   // aircraft-axis accelerations x, y, z (m/s^2), zero outside
  std::array<Table, 3> angular_tables;  // angular accelerations about aircraft x, y, z (rad/s^2)
  Vec3 initial_velocity = Vec3::Zero();          // aircraft axes, m/s
  Vec3 initial_angular_velocity = Vec3::Zero();  // aircraft axes, rad/s
  Mat3 initial_attitude = Mat3::Identity();      // aircraft axes -> inertial
  double gravity = kStandardGravity;             // m/s^2
};

// Acceleration of the aircraft origin in aircraft axes (m/s^2): -pulse * impact vector + tables.
Vec3 aircraft_linear_acceleration(const CrashModel& m, double t);
Vec3 aircraft_angular_acceleration(const CrashModel& m, double t);

struct AircraftState {
  double t = 0.0;
  Vec3 position = Vec3::Zero();      // origin of aircraft axes, inertial, m
  Vec3 velocity = Vec3::Zero();      // inertial, m/s
  Vec3 acceleration = Vec3::Zero();  // inertial, m/s^2
  Mat3 rotation = Mat3::Identity();  // aircraft axes -> inertial
  Vec3 angular_velocity = Vec3::Zero();  // inertial axes, rad/s
  Vec3 body_acceleration = Vec3::Zero();  // aircraft axes, m/s^2 (what a sled accelerometer reads, less gravity)
};

// The trajectory tabulated at a fixed interval by classical RK4 (4th order; 10 us by default),
// then interpolated by cubic Hermite polynomials: C1 in position and velocity.
// Point i is at time i * dt (computed, not stored: the same bits as the integrator's t).
struct AircraftTrajectory {
  double dt = 0.0;
  std::vector<Vec3> position, velocity, acceleration;  // inertial
  // Aircraft -> inertial, and the rate in aircraft axes (rad/s): one entry each when constant
  // (no angular motion), which is then that of every point.
  std::vector<Quat> attitude;
  std::vector<Vec3> body_rate;
  std::size_t size() const { return position.size(); }
  double time(std::size_t i) const { return static_cast<double>(i) * dt; }
};

AircraftTrajectory integrate_aircraft_motion(const CrashModel& m, double t_end, double dt = 1e-5);
// State at time t (clamped to the tabulated range). No allocation.
void evaluate_aircraft(const CrashModel& m, const AircraftTrajectory& traj, double t, AircraftState& out);

}  // namespace seatsim
