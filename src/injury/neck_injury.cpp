#include "injury/neck_injury.hpp"

#include <algorithm>

namespace seatsim {

NijResult compute_nij(std::span<const double> fx_N, std::span<const double> fz_N,
                      std::span<const double> my_N_m, double dt_s, double t0_s,
                      const NijIntercepts& c) {
  NijResult r;
  r.t_s = t0_s;
  const std::size_t n = std::min({fx_N.size(), fz_N.size(), my_N_m.size()});
  for (std::size_t k = 0; k < n; ++k) {
    const double fz = fz_N[k];
    const double m = my_N_m[k] - c.condyle_offset_m * fx_N[k];
    const bool tension = fz >= 0.0, flexion = m >= 0.0;
    const double nf = tension ? fz / c.tension_N : -fz / c.compression_N;
    const double nm = flexion ? m / c.flexion_N_m : -m / c.extension_N_m;
    const double v = nf + nm;
    double& slot = tension ? (flexion ? r.ntf : r.nte) : (flexion ? r.ncf : r.nce);
    slot = std::max(slot, v);
    if (v > r.nij) {
      r.nij = v;
      r.load_case = tension ? (flexion ? "NTF" : "NTE") : (flexion ? "NCF" : "NCE");
      r.t_s = t0_s + static_cast<double>(k) * dt_s;
    }
  }
  return r;
}

}  // namespace seatsim
