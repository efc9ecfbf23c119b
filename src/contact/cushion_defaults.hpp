#pragma once
// Default seat-cushion characteristic for cases that give none.
#include <string_view>

#include "contact/force_deflection.hpp"

namespace seatsim {

// data.md §5.2, tag [D] (an engineering estimate for a 75 mm polyurethane bottom cushion in the
// paper's three-point form, not a measured curve): point 1 (10 mm, 200 N) end of the linear
// elastic part, point 2 (50 mm, 1200 N) end of the plateau, point 3 (65 mm, 10 kN) densification,
// the 2-3 slope (~587 kN/m) continuing beyond. Rate coefficient 0 (no rate data).
inline constexpr ForceDeflectionCurve kDefaultBottomCushion{{0.010, 0.050, 0.065}, {200.0, 1200.0, 10000.0}, 0.0};
inline constexpr std::string_view kDefaultBottomCushionAssumption =
    "default bottom cushion: data.md §5.2 [D] three-point curve (10 mm, 200 N), (50 mm, 1.2 kN), (65 mm, 10 kN), C = 0";

}  // namespace seatsim
