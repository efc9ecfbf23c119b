#include "dynamics/forward_dynamics.hpp"

#include <cmath>
#include <utility>

#include "dynamics/inverse_dynamics.hpp"
#include "dynamics/joint_resistance.hpp"
#include "dynamics/mass_matrix.hpp"
#include "math/pack4.hpp"

namespace seatsim {

namespace {
// Parent of each DOF in the kinematic tree: the previous DOF of the same joint, else the last DOF
// of the parent segment's joint (-1 for the first pelvis DOF). The v ordering is topological, so
// lambda(k) < k, and A_ij != 0 only when i and j lie on one root path.
constexpr std::array<int, kNv> make_dof_parents() {
  std::array<int, kNv> lambda{};
  for (int i = 0; i < kNumSegments; ++i) {
    const SegmentLayout& L = kSegmentLayout[i];
    for (int k = 0; k < L.nv; ++k) {
      if (k > 0) {
        lambda[L.v_index + k] = L.v_index + k - 1;
      } else if (L.parent < 0) {
        lambda[L.v_index] = -1;
      } else {
        const SegmentLayout& P = kSegmentLayout[L.parent];
        lambda[L.v_index] = P.v_index + P.nv - 1;
      }
    }
  }
  return lambda;
}
constexpr std::array<int, kNv> kDofParent = make_dof_parents();

// The strict ancestors of each DOF, A(k) = {lambda(k), lambda(lambda(k)), ...}, as at most two
// contiguous index ranges [0, g) and [s, e) with g <= s <= e <= k (for this tree: the pelvis and
// the trunk above a limb, then the limb's own proximal DOFs). The factorisation and the solve then
// run over contiguous column segments (vectorisable) instead of chasing parent links.
struct AncestorRanges {
  std::array<int, kNv> g{}, s{}, e{};
};
constexpr AncestorRanges make_ancestor_ranges() {
  AncestorRanges r;
  for (int k = 0; k < kNv; ++k) {
    std::array<bool, kNv> anc{};
    for (int i = kDofParent[k]; i >= 0; i = kDofParent[i]) anc[i] = true;
    int g = 0;
    while (g < k && anc[g]) ++g;
    int s = g;
    while (s < k && !anc[s]) ++s;
    int e = s;
    while (e < k && anc[e]) ++e;
    if (s == e) s = e = g;
    r.g[k] = g;
    r.s[k] = s;
    r.e[k] = e;
  }
  return r;
}
constexpr AncestorRanges kAncestors = make_ancestor_ranges();

// Every ancestor set really is those two ranges (else the layout needs a third range).
constexpr bool ancestor_ranges_exact() {
  for (int k = 0; k < kNv; ++k) {
    std::array<bool, kNv> anc{};
    for (int i = kDofParent[k]; i >= 0; i = kDofParent[i]) anc[i] = true;
    for (int j = 0; j < kNv; ++j) {
      const bool in = j < kAncestors.g[k] || (j >= kAncestors.s[k] && j < kAncestors.e[k]);
      if (in != anc[j]) return false;
    }
  }
  return true;
}
static_assert(ancestor_ranges_exact(), "a DOF's ancestors do not form two contiguous ranges");

// y[0..N) -= a x[0..N) with N a compile-time constant, four (then two, then one) elements per
// operation: GCC's generic vectors, packed AVX where the build has it, SSE2 pairs otherwise. Each
// element gets the one product and difference of the scalar loop (no FMA: -ffp-contract=off), so
// the result is bit-for-bit that loop's. y and x never overlap (different columns, or a column
// and the rhs). Loads and stores through memcpy: the columns are only 8-byte aligned.
using pack4::load_pack;
using pack4::Pack2;
using pack4::Pack4;
using pack4::store_pack;
template <int N>
inline void axpy_minus_fixed(double* __restrict__ y, const double* __restrict__ x, double a) {
  if constexpr (N >= 4) {
    const Pack4 av = {a, a, a, a};
    store_pack(y, load_pack<Pack4>(y) - av * load_pack<Pack4>(x));
    axpy_minus_fixed<N - 4>(y + 4, x + 4, a);
  } else if constexpr (N >= 2) {
    const Pack2 av = {a, a};
    store_pack(y, load_pack<Pack2>(y) - av * load_pack<Pack2>(x));
    axpy_minus_fixed<N - 2>(y + 2, x + 2, a);
  } else if constexpr (N == 1) {
    y[0] -= a * x[0];
  }
}
// y[0..N) *= a, the same way.
template <int N>
inline void scale_fixed(double* y, double a) {
  if constexpr (N >= 4) {
    const Pack4 av = {a, a, a, a};
    store_pack(y, load_pack<Pack4>(y) * av);
    scale_fixed<N - 4>(y + 4, a);
  } else if constexpr (N >= 2) {
    const Pack2 av = {a, a};
    store_pack(y, load_pack<Pack2>(y) * av);
    scale_fixed<N - 2>(y + 2, a);
  } else if constexpr (N == 1) {
    y[0] *= a;
  }
}

// y[0..N) = ((y - a2 x2) - a1 x1) - a0 x0: three consecutive axpy_minus_fixed on y in one pass
// (the same three products and differences per element, in that order).
template <int N>
inline void axpy3_minus_fixed(double* __restrict__ y, const double* __restrict__ x2, double a2,
                              const double* __restrict__ x1, double a1, const double* __restrict__ x0,
                              double a0) {
  if constexpr (N >= 4) {
    const Pack4 b2 = {a2, a2, a2, a2}, b1 = {a1, a1, a1, a1}, b0 = {a0, a0, a0, a0};
    store_pack(y, ((load_pack<Pack4>(y) - b2 * load_pack<Pack4>(x2)) - b1 * load_pack<Pack4>(x1)) -
                      b0 * load_pack<Pack4>(x0));
    axpy3_minus_fixed<N - 4>(y + 4, x2 + 4, a2, x1 + 4, a1, x0 + 4, a0);
  } else if constexpr (N >= 2) {
    const Pack2 b2 = {a2, a2}, b1 = {a1, a1}, b0 = {a0, a0};
    store_pack(y, ((load_pack<Pack2>(y) - b2 * load_pack<Pack2>(x2)) - b1 * load_pack<Pack2>(x1)) -
                      b0 * load_pack<Pack2>(x0));
    axpy3_minus_fixed<N - 2>(y + 2, x2 + 2, a2, x1 + 2, a1, x0 + 2, a0);
  } else if constexpr (N == 1) {
    y[0] = ((y[0] - a2 * x2[0]) - a1 * x1[0]) - a0 * x0[0];
  }
}

// Column I's update in step K: H(A(i) + i, i) -= L(K, i) L(K, A(i) + i), where A(i) + i is
// A(K) up to i: rows [0, min(g, I + 1)) and, for I in the second range, [s, I].
template <int K, int I>
inline void factor_update_column(MatV& h) {
  constexpr int g = kAncestors.g[K], s = kAncestors.s[K];
  double* ck = &h(0, K);
  double* ci = &h(0, I);
  const double lki = ck[I];
  if constexpr (I < g) {
    axpy_minus_fixed<I + 1>(ci, ck, lki);
  } else {
    axpy_minus_fixed<g>(ci, ck, lki);
    axpy_minus_fixed<I - s + 1>(ci + s, ck + s, lki);
  }
}
// Columns First, First + 1, ... of step K.
template <int K, int First, int... I>
inline void factor_update_columns(MatV& h, std::integer_sequence<int, I...>) {
  (factor_update_column<K, First + I>(h), ...);
}

// Step k of Featherstone 2008, Table 6.3 (LTL), with k a compile-time constant so every loop
// bound is one and the whole factorisation is straight-line code. L(k, i) (k > i) is stored at
// (i, k): column k of the stored matrix holds L(k, A(k)) contiguously per range. Each element
// receives the same operations in the same order as the textbook loop over parent links (the
// second range's columns, then the first's, ascending within each, as before: different columns,
// so the order between them does not matter for any element).
template <int K>
inline void factor_scale(MatV& h) {
  constexpr int g = kAncestors.g[K], s = kAncestors.s[K], e = kAncestors.e[K];
  double* ck = &h(0, K);
  ck[K] = std::sqrt(ck[K]);
  const double inv = 1.0 / ck[K];
  scale_fixed<g>(ck, inv);
  scale_fixed<e - s>(ck + s, inv);
}
template <int K>
inline void factor_step(MatV& h) {
  constexpr int g = kAncestors.g[K], s = kAncestors.s[K], e = kAncestors.e[K];
  factor_scale<K>(h);
  factor_update_columns<K, s>(h, std::make_integer_sequence<int, e - s>{});
  factor_update_columns<K, 0>(h, std::make_integer_sequence<int, g>{});
}

// Column I (a common ancestor of K0, K0 + 1, K0 + 2) updated by the three steps K0 + 2, K0 + 1,
// K0 in one pass: rows A(K0) up to I, the same for all three (A(K0 + 1) = A(K0) + {K0}, ...).
template <int K0, int I>
inline void factor_update_column3(MatV& h) {
  constexpr int g = kAncestors.g[K0], s = kAncestors.s[K0];
  const double* c2 = &h(0, K0 + 2);
  const double* c1 = &h(0, K0 + 1);
  const double* c0 = &h(0, K0);
  double* ci = &h(0, I);
  if constexpr (I < g) {
    axpy3_minus_fixed<I + 1>(ci, c2, c2[I], c1, c1[I], c0, c0[I]);
  } else {
    axpy3_minus_fixed<g>(ci, c2, c2[I], c1, c1[I], c0, c0[I]);
    axpy3_minus_fixed<I - s + 1>(ci + s, c2 + s, c2[I], c1 + s, c1[I], c0 + s, c0[I]);
  }
}
template <int K0, int First, int... I>
inline void factor_update_columns3(MatV& h, std::integer_sequence<int, I...>) {
  (factor_update_column3<K0, First + I>(h), ...);
}

// The three steps of a ball joint's DOFs K0 < K0 + 1 < K0 + 2 (a chain: each the parent of the
// next), reordered by column, never within one: step K0 + 2 on columns K0 + 1 and K0, step K0 + 1
// on column K0, then the common ancestors' columns take the three steps' updates fused
// (factor_update_column3). Every element receives the same operations in the same order as in
// three factor_steps.
template <int K0>
inline void factor_joint3(MatV& h) {
  static_assert(kDofParent[K0 + 1] == K0 && kDofParent[K0 + 2] == K0 + 1, "a 3-DOF chain");
  constexpr int g = kAncestors.g[K0], s = kAncestors.s[K0], e = kAncestors.e[K0];
  factor_scale<K0 + 2>(h);
  factor_update_column<K0 + 2, K0 + 1>(h);
  factor_update_column<K0 + 2, K0>(h);
  factor_scale<K0 + 1>(h);
  factor_update_column<K0 + 1, K0>(h);
  factor_scale<K0>(h);
  factor_update_columns3<K0, s>(h, std::make_integer_sequence<int, e - s>{});
  factor_update_columns3<K0, 0>(h, std::make_integer_sequence<int, g>{});
}

// DOF K is the last of a ball joint (or the pelvis's rotation or translation triple): the
// fused three steps; the first or middle of one: nothing (done with the last); else one step.
constexpr bool is_triple_last(int k) {
  for (int i = 0; i < kNumSegments; ++i) {
    const SegmentLayout& L = kSegmentLayout[i];
    if (L.nv == 3 && k == L.v_index + 2) return true;
    if (L.nv == 6 && (k == L.v_index + 2 || k == L.v_index + 5)) return true;
  }
  return false;
}
constexpr bool in_triple(int k) {
  return is_triple_last(k) || (k + 1 < kNv && is_triple_last(k + 1)) || (k + 2 < kNv && is_triple_last(k + 2));
}
template <int K>
inline void factor_dof(MatV& h) {
  if constexpr (is_triple_last(K)) {
    factor_joint3<K - 2>(h);
  } else if constexpr (!in_triple(K)) {
    factor_step<K>(h);
  }
}

template <int... J>
inline void factor_all(MatV& h, std::integer_sequence<int, J...>) {
  (factor_dof<kNv - 1 - J>(h), ...);  // k = n-1 down to 0
}
}  // namespace

void factor_tree_cholesky(MatV& h) { factor_all(h, std::make_integer_sequence<int, kNv>{}); }

namespace {
// Table 6.4, x = L^-T b, for DOF I (descending I): x_I /= L_II; x_A(I) -= L(I, A(I)) x_I.
template <int I>
inline void solve_lt_step(const MatV& l, VecV& x) {
  constexpr int g = kAncestors.g[I], s = kAncestors.s[I], e = kAncestors.e[I];
  const double* ci = &l(0, I);
  x[I] /= ci[I];
  const double xi = x[I];
  axpy_minus_fixed<g>(x.data(), ci, xi);
  axpy_minus_fixed<e - s>(x.data() + s, ci + s, xi);
}
// xi -= c[j] x[j] for j = E - 1 down to S: the products four (two) at a time, being independent,
// the differences one by one in that order, as the scalar loop takes them.
template <int S, int E>
inline void subtract_products_descending(double& xi, const double* c, const double* x) {
  if constexpr (E - S >= 4) {
    const Pack4 p = load_pack<Pack4>(c + E - 4) * load_pack<Pack4>(x + E - 4);
    xi = (((xi - p[3]) - p[2]) - p[1]) - p[0];
    subtract_products_descending<S, E - 4>(xi, c, x);
  } else if constexpr (E - S >= 2) {
    const Pack2 p = load_pack<Pack2>(c + E - 2) * load_pack<Pack2>(x + E - 2);
    xi = (xi - p[1]) - p[0];
    subtract_products_descending<S, E - 2>(xi, c, x);
  } else if constexpr (E - S == 1) {
    xi -= c[S] * x[S];
  }
}
// x = L^-1 x for DOF I (ascending I), ancestors nearest first (descending index), the order of
// the parent-link walk.
template <int I>
inline void solve_l_step(const MatV& l, VecV& x) {
  constexpr int g = kAncestors.g[I], s = kAncestors.s[I], e = kAncestors.e[I];
  const double* ci = &l(0, I);
  double xi = x[I];
  subtract_products_descending<s, e>(xi, ci, x.data());
  subtract_products_descending<0, g>(xi, ci, x.data());
  x[I] = xi / ci[I];
}
template <int... J>
inline void solve_all(const MatV& l, VecV& x, std::integer_sequence<int, J...>) {
  (solve_lt_step<kNv - 1 - J>(l, x), ...);
  (solve_l_step<J>(l, x), ...);
}
}  // namespace

void solve_tree_cholesky(const MatV& l, VecV& x) {
  // Featherstone 2008, Table 6.4: x = L^-1 L^-T b.
  solve_all(l, x, std::make_integer_sequence<int, kNv>{});
}

void compute_forward_dynamics(const OccupantModel& model, OccupantData& d, const Vec3& gravity) {
  // R of Eq. (2).
  compute_joint_resistance(model, d);
  // -(B + P + Q): the generalised force that would hold vdot = 0.
  compute_bias_forces(model, d, gravity, d.bias);
  // A of Eq. (2), its upper triangle built straight into the matrix factored in place below (the
  // factor reads and writes only those entries, so nothing is zeroed or copied).
  compute_mass_matrix_upper(model, d, d.factor);

  // Solve A vdot = R - bias. A locked DOF gets a unit row and column and zero force, so its vdot
  // is 0 and the free DOFs see only their own block of A.
  d.vdot = d.joint_resistance - d.bias;
  // Usually nothing is locked: one pass over the 29 flags (which the compiler can OR in wide
  // words) instead of a test and branch per DOF.
  bool any_locked = false;
  for (const bool l : model.locked) any_locked |= l;
  for (int k = 0; any_locked && k < kNv; ++k) {
    if (!model.locked[k]) continue;
    d.factor.row(k).setZero();
    d.factor.col(k).setZero();
    d.factor(k, k) = 1.0;
    d.vdot[k] = 0.0;
  }
  factor_tree_cholesky(d.factor);
  solve_tree_cholesky(d.factor, d.vdot);
}

}  // namespace seatsim
