#pragma once
// Neck injury criterion Nij (FMVSS 208 S6.6; criteria.md §4.1):
// Nij(t) = Fz/Fzc + M_OCy/Myc for the one of NTE, NTF, NCE, NCF that the signs of Fz and M_OCy
// select, with M_OCy = My - D Fx the moment about the occipital condyle.
#include <span>
#include <string_view>

namespace seatsim {

// Hybrid III 50th male, in position [V] (criteria.md §4.1: pyisomme calculate_neck_nij,
// NI DIAdem, Humanetics; FMVSS 208 S6.6 as recalled) and D = 0.01778 m [V] (Euro NCAP TB-021).
struct NijIntercepts {
  double tension_N = 6806.0;     // Fzc in tension (1530 lbf)
  double compression_N = 6160.0; // Fzc in compression (1385 lbf)
  double flexion_N_m = 310.0;    // Myc in flexion (229 lb ft)
  double extension_N_m = 135.0;  // Myc in extension (100 lb ft)
  double condyle_offset_m = 0.01778;  // D: load cell to occipital condyle
};

struct NijResult {
  double nte = 0.0, ntf = 0.0, nce = 0.0, ncf = 0.0;  // maximum of each case over time
  double nij = 0.0;                                    // largest of the four
  std::string_view load_case = "none";                 // "NTE", "NTF", "NCE", "NCF"
  double t_s = 0.0;                                    // time of the maximum, s
};

// Inputs: upper-neck load-cell Fx, Fz (N) and My (N m), J211 signs (Fz > 0 tension, M_OCy > 0
// flexion), sampled every dt_s from t0_s. Fz >= 0 counts as tension, M_OCy >= 0 as flexion.
NijResult compute_nij(std::span<const double> fx_N, std::span<const double> fz_N,
                      std::span<const double> my_N_m, double dt_s, double t0_s,
                      const NijIntercepts& c = {});

}  // namespace seatsim
