#pragma once
// Axis ranges for the static (PNG) plots: the data range, widened to round tick values, so the
// curves fill the frame whatever their magnitude (a 20 g pulse and a 20 kN load alike).
#include <span>

namespace seatsim {

struct AxisRange {
  double lo = 0.0, hi = 1.0;  // axis ends, multiples of step
  double step = 0.5;          // tick spacing: 1, 2 or 5 x 10^k
};

// The smallest range [lo, hi] holding min(values) and max(values) (non-finite values ignored)
// widened by `margin` (3 %) of their span at each end that is not 0, whose ends are multiples of a 1-2-5 step giving 4 to 10 intervals. A constant (or
// empty) series gets the range of its value +- 1 (or +- 10 % when |value| > 10), so it is drawn
// mid-frame rather than on an edge.
AxisRange nice_axis(std::span<const double> values, double margin = 0.03);
AxisRange nice_axis(double min, double max, double margin = 0.03);

}  // namespace seatsim
