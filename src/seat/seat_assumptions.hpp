#pragma once
// Modelling choices of the seat module that neither the paper nor /work/shared/reference fixes,
// each with its reasoning; a run that uses the finite-element seat lists them in `assumptions`.
#include <array>
#include <string_view>

#include "seat/energy_absorber.hpp"

namespace seatsim {

inline constexpr std::array<std::string_view, 7> kSeatAssumptions = {
    "seat yield condition sqrt((My/Mpy)^2+(Mz/Mpz)^2)+(N/Np)^2=1 at beam ends, torsion and shear neglected "
    "(Neal 1977 axial-moment interaction for rectangles; approximate for tubes)",
    "seat plastic hinges perfectly plastic with normal flow; a hinge whose rotation reverses unloads elastically",
    "seat pan membrane: CST plane stress diaphragm; out-of-plane pan load reaches the frame by harmonic (tensioned-membrane) weights, no pan sag",
    "seat analysis small-displacement (linear geometry), quasi-static (frame inertia neglected, as in the paper)",
    "seat cushion load spread over nine pan nodes with paraboloid weights 1 - r^2/R^2, R = tenth-nearest node",
    kAbsorberOnsetAssumption,
    kAbsorberBottomingAssumption,
};

}  // namespace seatsim
