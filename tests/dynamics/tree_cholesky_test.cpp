// The tree-sparse LTL factorisation and solve (forward_dynamics.cpp: unrolled, packed over two
// contiguous ancestor ranges) against the textbook algorithms written here with parent links,
// Featherstone 2008, Table 6.3 (factor) and Table 6.4 (x = L^-1 L^-T b), bit for bit: the packed
// code gives every element the same products and differences in the same order. One deliberate
// difference from the printed Table 6.3: H_ki is multiplied by 1 / H_kk (one division per DOF, as
// the library does) instead of divided by H_kk.
#include <gtest/gtest.h>

#include <cmath>

#include "dynamics/forward_dynamics.hpp"
#include "dynamics/mass_matrix.hpp"
#include "test_model.hpp"

namespace seatsim {
namespace tree_cholesky_test {

// lambda(k) from kSegmentLayout's parent links alone (no ancestor ranges).
std::array<int, kNv> dof_parents() {
  std::array<int, kNv> lambda{};
  for (int s = 0; s < kNumSegments; ++s) {
    const SegmentLayout& L = kSegmentLayout[static_cast<std::size_t>(s)];
    for (int k = 0; k < L.nv; ++k)
      lambda[static_cast<std::size_t>(L.v_index + k)] =
          k > 0 ? L.v_index + k - 1
          : L.parent < 0 ? -1
          : kSegmentLayout[static_cast<std::size_t>(L.parent)].v_index +
                kSegmentLayout[static_cast<std::size_t>(L.parent)].nv - 1;
  }
  return lambda;
}

// Table 6.3 on the full symmetric H (lower triangle used, H(k, i) = L_ki for k > i).
MatV textbook_factor(MatV h) {
  const std::array<int, kNv> lambda = dof_parents();
  auto lam = [&](int i) { return lambda[static_cast<std::size_t>(i)]; };
  for (int k = kNv - 1; k >= 0; --k) {
    h(k, k) = std::sqrt(h(k, k));
    const double inv = 1.0 / h(k, k);
    for (int i = lam(k); i >= 0; i = lam(i)) h(k, i) *= inv;
    for (int i = lam(k); i >= 0; i = lam(i))
      for (int j = i; j >= 0; j = lam(j)) h(i, j) = h(i, j) - h(k, i) * h(k, j);
  }
  return h;
}

// Table 6.4 with L in the lower triangle of l.
VecV textbook_solve(const MatV& l, VecV x) {
  const std::array<int, kNv> lambda = dof_parents();
  auto lam = [&](int i) { return lambda[static_cast<std::size_t>(i)]; };
  for (int i = kNv - 1; i >= 0; --i) {
    x[i] = x[i] / l(i, i);
    for (int j = lam(i); j >= 0; j = lam(j)) x[j] = x[j] - l(i, j) * x[i];
  }
  for (int i = 0; i < kNv; ++i) {
    for (int j = lam(i); j >= 0; j = lam(j)) x[i] = x[i] - l(i, j) * x[j];
    x[i] = x[i] / l(i, i);
  }
  return x;
}

TEST(TreeCholesky, FactorAndSolveEqualTheTextbookParentLinkLoopsBitForBit) {
  const std::array<int, kNv> lambda = dof_parents();
  int compared = 0;
  for (unsigned seed = 1; seed <= 12; ++seed) {
    const OccupantModel m = testing::make_random_model(seed);
    OccupantData d;
    testing::set_random_state(d, seed + 300, 1.0);
    compute_kinematics(m, d);
    compute_mass_matrix(m, d);
    // The factor reads the upper triangle, the textbook loops the lower one: one symmetric A (the
    // CRBA's diagonal blocks need not be symmetric to the last bit).
    MatV a = d.mass_matrix.triangularView<Eigen::Upper>();
    a.triangularView<Eigen::StrictlyLower>() = a.transpose();
    const MatV reference = textbook_factor(a);
    MatV packed = a;
    factor_tree_cholesky(packed);
    for (int k = 0; k < kNv; ++k)
      for (int i = k; i >= 0; i = lambda[static_cast<std::size_t>(i)]) {
        ASSERT_EQ(packed(i, k), reference(k, i)) << "seed " << seed << " L(" << k << "," << i << ")";
        ++compared;
      }
    // The strict lower triangle is not touched (the factor keeps it as it was).
    for (int k = 0; k < kNv; ++k)
      for (int i = k + 1; i < kNv; ++i) ASSERT_EQ(packed(i, k), a(i, k));
    VecV b;
    for (int k = 0; k < kNv; ++k) b[k] = std::cos(0.3 * seed + k) * (1.0 + k);
    const VecV x_ref = textbook_solve(reference, b);
    VecV x = b;
    solve_tree_cholesky(packed, x);
    for (int k = 0; k < kNv; ++k) ASSERT_EQ(x[k], x_ref[k]) << "seed " << seed << " dof " << k;
    // Not vacuous: the solution solves A x = b.
    EXPECT_LT((a * x - b).norm(), 1e-10 * b.norm());
  }
  EXPECT_GT(compared, 12 * kNv * 5);
}

}  // namespace tree_cholesky_test
}  // namespace seatsim
