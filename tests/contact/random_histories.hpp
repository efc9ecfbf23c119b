#pragma once
// Random deflection histories through every branch of the Fig. 4 element, for the tests that
// hold a faster form of its force against the plain one: for each curve, 40 runs of 200 random
// commits (steps of up to 15 % of 1.3 x the curve's last deflection, kept within
// [-1 %, 100 %] of that span); after each commit of deflection d visit(curve, state, d, probe) is
// called, probe() drawing a random trial deflection over the span. Returns how often each branch was committed.
#include <algorithm>
#include <array>
#include <random>
#include <span>

#include "contact/force_deflection.hpp"

namespace seatsim::test {

template <class Visit>
std::array<int, 3> for_random_histories(std::span<const ForceDeflectionCurve> curves, unsigned seed, Visit&& visit) {
  std::mt19937 rng(seed);
  std::array<int, 3> branch_seen{};
  for (const ForceDeflectionCurve& c : curves) {
    const double span = 1.3 * c.deflection[2];
    std::uniform_real_distribution<double> step(-0.15 * span, 0.15 * span), probe_dist(-0.05 * span, span);
    const auto probe = [&] { return probe_dist(rng); };
    for (int run = 0; run < 40; ++run) {
      ForceDeflectionState s;
      double d = 0.0;
      for (int k = 0; k < 200; ++k) {
        d = std::clamp(d + step(rng), -0.01 * span, span);
        commit_deflection(c, s, d);
        ++branch_seen[static_cast<std::size_t>(s.branch)];
        visit(c, s, d, probe);
      }
    }
  }
  return branch_seen;
}

}  // namespace seatsim::test
