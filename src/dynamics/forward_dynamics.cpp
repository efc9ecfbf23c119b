#include "dynamics/forward_dynamics.hpp"

#include <cmath>

#include "dynamics/inverse_dynamics.hpp"
#include "dynamics/joint_resistance.hpp"
#include "dynamics/mass_matrix.hpp"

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

// Each DOF's root path (itself first, then lambda(k), lambda(lambda(k)), ...) as a flat list, so
// the factorisation loops run over contiguous indices instead of chasing parent links.
struct RootPaths {
  std::array<std::array<int, kNv>, kNv> dof{};
  std::array<int, kNv> length{};
};
constexpr RootPaths make_root_paths() {
  RootPaths r;
  for (int k = 0; k < kNv; ++k) {
    int n = 0;
    for (int i = k; i >= 0; i = kDofParent[i]) r.dof[k][n++] = i;
    r.length[k] = n;
  }
  return r;
}
constexpr RootPaths kRootPaths = make_root_paths();
}  // namespace

void factor_tree_cholesky(MatV& h) {
  // Featherstone 2008, Table 6.3 (LTL): no fill-in outside the root paths. L(k, i) (k > i) is
  // stored at (i, k), so the inner loops walk down contiguous columns of the column-major matrix.
  for (int k = kNv - 1; k >= 0; --k) {
    const auto& path = kRootPaths.dof[k];
    const int n = kRootPaths.length[k];
    h(k, k) = std::sqrt(h(k, k));
    const double inv = 1.0 / h(k, k);
    for (int a = 1; a < n; ++a) h(path[a], k) *= inv;
    // The root path of an ancestor path[a] is the tail path[a..n).
    for (int a = 1; a < n; ++a) {
      const int i = path[a];
      const double lki = h(i, k);
      for (int b = a; b < n; ++b) h(path[b], i) -= lki * h(path[b], k);
    }
  }
}

void solve_tree_cholesky(const MatV& l, VecV& x) {
  // Featherstone 2008, Table 6.4: x = L^-1 L^-T b.
  for (int i = kNv - 1; i >= 0; --i) {
    const auto& path = kRootPaths.dof[i];
    x[i] /= l(i, i);
    for (int a = 1; a < kRootPaths.length[i]; ++a) x[path[a]] -= l(path[a], i) * x[i];
  }
  for (int i = 0; i < kNv; ++i) {
    const auto& path = kRootPaths.dof[i];
    double xi = x[i];
    for (int a = 1; a < kRootPaths.length[i]; ++a) xi -= l(path[a], i) * x[path[a]];
    x[i] = xi / l(i, i);
  }
}

void compute_forward_dynamics(const OccupantModel& model, OccupantData& d, const Vec3& gravity) {
  // R of Eq. (2).
  compute_joint_resistance(model, d);
  // -(B + P + Q): the generalised force that would hold vdot = 0.
  compute_inverse_dynamics(model, d, VecV::Zero(), gravity, d.bias);
  // A of Eq. (2).
  compute_mass_matrix(model, d);

  // Solve A vdot = R - bias. A locked DOF gets a unit row and column and zero force, so its vdot
  // is 0 and the free DOFs see only their own block of A.
  d.vdot = d.joint_resistance - d.bias;
  d.factor = d.mass_matrix;
  for (int k = 0; k < kNv; ++k) {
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
