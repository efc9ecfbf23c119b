#pragma once
// Spearman's rank correlation (Spearman 1904): the Pearson correlation of the ranks, ties given
// their average rank, so a monotone relation of any shape scores +-1. The sweep report ranks the
// influence of each parameter on each criterion by it.
#include <optional>
#include <vector>

namespace seatsim {

// 1-based ranks of x; tied values share the mean of the ranks they span.
std::vector<double> average_ranks(const std::vector<double>& x);

// rho in [-1, 1]; nothing for fewer than 3 pairs or when either variable is constant.
std::optional<double> spearman_rho(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace seatsim
