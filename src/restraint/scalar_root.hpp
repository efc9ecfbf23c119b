#pragma once
// Bracketed root of a monotone scalar function by the Illinois variant of regula falsi
// (Dowell & Jarratt 1971): superlinear, never leaves the bracket, no allocation. Used for the
// capstan split of a section and the reel payout, where f is monotone but only piecewise smooth.
#include <cmath>

namespace seatsim {

// Root of f in [a, b] given f(a) and f(b) of opposite sign (or one zero); returns the end with
// the smaller |f| if they have the same sign. Stops after `max_iterations` or when the bracket
// is narrower than `tolerance`.
template <class F>
double find_bracketed_root(F&& f, double a, double b, double fa, double fb, double tolerance, int max_iterations) {
  if (fa == 0.0) return a;
  if (fb == 0.0) return b;
  if ((fa > 0.0) == (fb > 0.0)) return std::abs(fa) < std::abs(fb) ? a : b;
  int side = 0;
  double c = a;
  for (int i = 0; i < max_iterations && std::abs(b - a) > tolerance; ++i) {
    c = (a * fb - b * fa) / (fb - fa);
    const double fc = f(c);
    if (fc == 0.0) return c;
    if ((fc > 0.0) == (fb > 0.0)) {
      b = c;
      fb = fc;
      if (side == -1) fa *= 0.5;
      side = -1;
    } else {
      a = c;
      fa = fc;
      if (side == 1) fb *= 0.5;
      side = 1;
    }
  }
  return c;
}

}  // namespace seatsim
