#pragma once
// A hinge's joint rotation about y, E = [c 0 s; 0 1 0; -s 0 c]: rotation_y (math/rotation.hpp)
// bit for bit, with its sine and cosine from one sincos call where glibc has it. glibc's sincos
// runs the code of its sin and cos on one range reduction (the same results, ~30 instructions
// less than the two calls; tests/dynamics/hinge_rotation_test.cpp checks the bits).
#include <cmath>

#include "math/types.hpp"

namespace seatsim {

// sin(a), cos(a) as std::sin and std::cos give them.
inline void sine_cosine(double a, double& s, double& c) {
#if defined(__GLIBC__)
  ::sincos(a, &s, &c);
#else
  s = std::sin(a);
  c = std::cos(a);
#endif
}

// E from its cosine and sine, entry by entry as rotation_y's comma initializer writes it.
inline void set_hinge_rotation(double c, double s, Mat3& e) {
  e(0, 0) = c, e(0, 1) = 0.0, e(0, 2) = s;
  e(1, 0) = 0.0, e(1, 1) = 1.0, e(1, 2) = 0.0;
  e(2, 0) = -s, e(2, 1) = 0.0, e(2, 2) = c;
}

}  // namespace seatsim
