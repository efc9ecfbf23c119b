#include "seat/seat_analysis.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

#include "seat/plastic_hinge.hpp"

namespace seatsim {
namespace {

// Pivot of the Jacobi-scaled tangent (unit diagonal) below which it is taken as singular.
// A mechanism leaves a pivot at round-off level (~1e-15); stiff seat frames stay above ~1e-8.
constexpr double kSingularPivot = 1e-10;
// A nodal 3 x 3 block eigenvalue below this fraction of the largest diagonal of its kind is null.
constexpr double kNullBlock = 1e-11;
// Current stiffness parameter (Bergan, Horrigmoe, Krakeland & Soreide, "Solution techniques for
// non-linear finite element problems", IJNME 12 (1978) 1677-1696): S = (Δpᵀ K_el⁻¹ Δp)/(Δpᵀ K_t⁻¹ Δp).
// Below this the tangent is a mechanism to working accuracy.
constexpr double kMinCurrentStiffness = 1e-5;

HingeCapacity capacity_of(const BeamData& b) { return {b.squash_load, b.plastic_moment_y, b.plastic_moment_z}; }

// Condensed tangent of one beam: released hinge modes G (columns at plastic ends) are eliminated,
// K_c = K − K G (GᵀKG)⁻¹ GᵀK, μ = −(GᵀKG)⁻¹ GᵀK d. Returns false if the two flows are dependent.
bool condense_beam(const Matrix12& k, const std::array<Vector12, 2>& flow, const std::array<bool, 2>& plastic,
                   Matrix12& kc, Eigen::Matrix<double, 2, 12>& mu) {
  kc = k;
  mu.setZero();
  const int count = int(plastic[0]) + int(plastic[1]);
  if (count == 0) return true;
  if (count == 1) {
    const Vector12& g = plastic[0] ? flow[0] : flow[1];
    const Vector12 kg = k * g;
    const double h = g.dot(kg);
    if (!(h > 0.0)) return false;
    kc -= kg * kg.transpose() / h;
    mu.row(plastic[0] ? 0 : 1) = -kg.transpose() / h;
    return true;
  }
  Eigen::Matrix<double, 12, 2> g;
  g.col(0) = flow[0];
  g.col(1) = flow[1];
  const Eigen::Matrix<double, 12, 2> kg = k * g;
  const Eigen::Matrix2d h = g.transpose() * kg;
  if (!(h.determinant() > 1e-10 * h(0, 0) * h(1, 1))) return false;
  const Eigen::Matrix2d hi = h.inverse();
  kc -= kg * hi * kg.transpose();
  mu = -hi * kg.transpose();
  return true;
}

// Local displacement of a beam from the full displacement vector.
Vector12 beam_local_displacement(const SeatModel& m, int e, const Eigen::VectorXd& u_full) {
  const BeamElement& b = m.description.beams[e];
  Vector12 d;
  d.head<6>() = u_full.segment<6>(6 * b.node1);
  d.tail<6>() = u_full.segment<6>(6 * b.node2);
  return m.beams[e].transform * d;
}

// Scatter a global element matrix over full DOFs `dofs` into the free-DOF matrix via the DOF map.
template <int N>
void scatter_matrix(const SeatModel& m, const Eigen::Matrix<double, N, N>& ke, const int (&dofs)[N], Eigen::MatrixXd& k) {
  for (int i = 0; i < N; ++i)
    for (const DofTerm& ti : dof_terms_of(m, dofs[i])) {
      const int fi = m.free_of_primary[ti.primary];
      if (fi < 0) continue;
      for (int j = 0; j < N; ++j) {
        const double kij = ke(i, j);
        if (kij == 0.0) continue;
        for (const DofTerm& tj : dof_terms_of(m, dofs[j])) {
          const int fj = m.free_of_primary[tj.primary];
          if (fj >= 0) k(fi, fj) += ti.coef * kij * tj.coef;
        }
      }
    }
}

// Internal nodal forces (what the elements take from the nodes), full DOFs, global.
void compute_internal_forces(const SeatModel& m, const SeatState& s, Eigen::VectorXd& fint) {
  const auto& d = m.description;
  fint.setZero();
  for (std::size_t e = 0; e < d.beams.size(); ++e) {
    const Vector12 fg = m.beams[e].transform.transpose() * s.beam_end_forces[e];
    fint.segment<6>(6 * d.beams[e].node1) += fg.head<6>();
    fint.segment<6>(6 * d.beams[e].node2) += fg.tail<6>();
  }
  for (std::size_t e = 0; e < d.membranes.size(); ++e) {
    const MembraneElement& me = d.membranes[e];
    const int nodes[3] = {me.node1, me.node2, me.node3};
    Vector9 u;
    for (int a = 0; a < 3; ++a) u.segment<3>(3 * a) = s.displacement.segment<3>(6 * nodes[a]);
    const Vector9 f = m.membrane_stiffness[e] * u;
    for (int a = 0; a < 3; ++a) fint.segment<3>(6 * nodes[a]) += f.segment<3>(3 * a);
  }
}

// Reduce a full-DOF load vector onto the free DOFs: f_free = Σ coef · f_full.
void reduce_to_free(const SeatModel& m, const Eigen::VectorXd& full, Eigen::VectorXd& free) {
  free.setZero();
  for (int j = 0; j < m.dof_count; ++j) {
    if (full(j) == 0.0) continue;
    for (const DofTerm& t : dof_terms_of(m, j))
      if (t.primary >= 0 && m.free_of_primary[t.primary] >= 0) free(m.free_of_primary[t.primary]) += t.coef * full(j);
  }
}

// Expand free-DOF displacements to all DOFs through the constraint map (supported primaries are zero).
void expand_to_full(const SeatModel& m, const Eigen::VectorXd& free, Eigen::VectorXd& full) {
  for (int j = 0; j < m.dof_count; ++j) {
    double u = 0.0;
    for (const DofTerm& t : dof_terms_of(m, j))
      if (t.primary >= 0 && m.free_of_primary[t.primary] >= 0) u += t.coef * free(m.free_of_primary[t.primary]);
    full(j) = u;
  }
}

// The full-DOF motion of a prescribed support increment alone: the terms of every DOF on held
// (supported) primaries, valued from `dc` (6 nodes; a supported primary is a held DOF of its
// own, non-slave node), free primaries zero.
void expand_prescribed(const SeatModel& m, const Eigen::VectorXd& dc, Eigen::VectorXd& full) {
  for (int j = 0; j < m.dof_count; ++j) {
    double u = 0.0;
    for (const DofTerm& t : dof_terms_of(m, j))
      if (t.primary >= 0 && m.free_of_primary[t.primary] < 0)
        u += t.coef * dc(6 * m.primary_node[t.primary] + m.primary_component[t.primary]);
    full(j) = u;
  }
}

// load_free −= K_fc du_c: the free DOFs' share of the tangent's forces under the prescribed
// increment alone (w.uc_full, from expand_prescribed), through the same DOF map as the loads.
void subtract_prescribed_load(const SeatModel& m, SeatState& s) {
  auto& w = s.work;
  const auto& d = m.description;
  w.fc_full.setZero();
  for (std::size_t e = 0; e < d.beams.size(); ++e) {
    const Vector12 dl = beam_local_displacement(m, static_cast<int>(e), w.uc_full);
    const Vector12 fg = m.beams[e].transform.transpose() * (w.beam_tangent[e] * dl);
    w.fc_full.segment<6>(6 * d.beams[e].node1) += fg.head<6>();
    w.fc_full.segment<6>(6 * d.beams[e].node2) += fg.tail<6>();
  }
  for (std::size_t e = 0; e < d.membranes.size(); ++e) {
    const MembraneElement& me = d.membranes[e];
    const int nodes[3] = {me.node1, me.node2, me.node3};
    Vector9 u;
    for (int a = 0; a < 3; ++a) u.segment<3>(3 * a) = w.uc_full.segment<3>(6 * nodes[a]);
    const Vector9 f = m.membrane_stiffness[e] * u;
    for (int a = 0; a < 3; ++a) w.fc_full.segment<3>(6 * nodes[a]) += f.segment<3>(3 * a);
  }
  reduce_to_free(m, w.fc_full, w.tmp_free);
  w.load_free -= w.tmp_free;
}

// x <- A⁻¹ x with A = Pᵀ L D Lᵀ P from Eigen's LDLT, in place and without temporaries (the
// steps of LDLT::solve; pivots were checked to be non-zero before).
void ldlt_solve_in_place(const Eigen::LDLT<Eigen::MatrixXd>& f, Eigen::VectorXd& x) {
  x = f.transpositionsP() * x;
  f.matrixL().solveInPlace(x);
  x.array() /= f.vectorD().array();
  f.matrixU().solveInPlace(x);
  x = f.transpositionsP().transpose() * x;
}

void push_event(SeatState& s, const HingeEvent& ev) {
  if (s.events.size() < s.events.capacity()) s.events.push_back(ev);
  else ++s.events_dropped;
}

// Assemble the tangent on the free DOFs and the reduced load increment (with a prescribed
// support increment: less K_fc du_c). Returns false on a mechanism detected at node level (a null
// nodal block that the load increment acts on).
bool assemble_tangent(const SeatModel& m, SeatState& s, bool prescribed = false) {
  auto& w = s.work;
  const auto& d = m.description;
  w.k_free = m.membrane_free_stiffness;  // constant part
  for (std::size_t e = 0; e < d.beams.size(); ++e) {
    std::array<bool, 2> plastic{s.hinges[e][0].status == HingeStatus::Plastic, s.hinges[e][1].status == HingeStatus::Plastic};
    const HingeCapacity cap = capacity_of(m.beams[e]);
    for (int end = 0; end < 2; ++end)
      if (plastic[end]) w.flow[e][end] = compute_hinge_flow(cap, s.beam_end_forces[e], end);
    if (!condense_beam(m.beams[e].local_stiffness, w.flow[e], plastic, w.beam_tangent[e], w.beam_mu[e])) {
      // Dependent flows (both ends on one axial mechanism): keep the later end elastic.
      s.hinges[e][1].status = HingeStatus::Elastic;
      --s.plastic_hinge_count;
      w.suppressed[e][1] = true;
      plastic[1] = false;
      condense_beam(m.beams[e].local_stiffness, w.flow[e], plastic, w.beam_tangent[e], w.beam_mu[e]);
    }
    const Matrix12& t = m.beams[e].transform;
    const Matrix12 kg = t.transpose() * w.beam_tangent[e] * t;
    int dofs[12];
    for (int k = 0; k < 6; ++k) { dofs[k] = 6 * d.beams[e].node1 + k; dofs[6 + k] = 6 * d.beams[e].node2 + k; }
    scatter_matrix<12>(m, kg, dofs, w.k_free);
  }
  reduce_to_free(m, w.dp_full, w.load_free);
  if (prescribed) subtract_prescribed_load(m, s);
  // Nodal null blocks. Every element matrix is positive semidefinite, so a null vector v of the
  // 3 x 3 block of one node's translations (or rotations) is a zero-energy mode of that node
  // alone: e.g. a node whose every element end has hinged, or a membrane-only (interior pan) node's rotation.
  // If the load increment does not act on it, it carries nothing and is held (a stiffness is
  // added along v only); if it does, the structure is a mechanism.
  double max_diag[2] = {0.0, 0.0};
  for (int p = 0; p < m.primary_count; ++p) {
    const int f = m.free_of_primary[p];
    if (f >= 0) max_diag[m.primary_component[p] / 3] = std::max(max_diag[m.primary_component[p] / 3], w.k_free(f, f));
  }
  const double load_norm = w.load_free.norm();
  for (int p0 = 0; p0 < m.primary_count; p0 += 3) {
    const int kind = m.primary_component[p0] / 3;
    const double ref = max_diag[kind] > 0.0 ? max_diag[kind] : 1.0;
    int idx[3];
    Eigen::Matrix3d block = Eigen::Matrix3d::Zero();
    for (int a = 0; a < 3; ++a) idx[a] = m.free_of_primary[p0 + a];
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        block(a, b) = (idx[a] >= 0 && idx[b] >= 0) ? w.k_free(idx[a], idx[b]) : (a == b ? ref : 0.0);
    // λ_min >= det / λ_max² >= det / trace² for a positive semidefinite block: skip clear cases.
    const double tr = block.trace();
    if (block.determinant() > kNullBlock * ref * tr * tr) continue;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(block);
    for (int q = 0; q < 3; ++q) {
      if (eig.eigenvalues()(q) > kNullBlock * ref) continue;
      const Eigen::Vector3d v = eig.eigenvectors().col(q);
      double load_on_mode = 0.0;
      for (int a = 0; a < 3; ++a)
        if (idx[a] >= 0) load_on_mode += v(a) * w.load_free(idx[a]);
      if (std::abs(load_on_mode) > 1e-12 * load_norm) return false;
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b)
          if (idx[a] >= 0 && idx[b] >= 0) w.k_free(idx[a], idx[b]) += ref * v(a) * v(b);
    }
  }
  return true;
}

// Solve the tangent system for the full-DOF displacement increment. False if singular.
bool solve_increment(const SeatModel& m, SeatState& s) {
  auto& w = s.work;
  const int n = m.free_count;
  for (int i = 0; i < n; ++i) {
    const double kii = w.k_free(i, i);
    if (!(kii > 0.0)) return false;
    w.scale(i) = 1.0 / std::sqrt(kii);
  }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) w.k_free(i, j) *= w.scale(i) * w.scale(j);
  w.ldlt.compute(w.k_free);
  if (w.ldlt.info() != Eigen::Success) return false;
  const auto& dvec = w.ldlt.vectorD();
  if (n > 0 && !(dvec.cwiseAbs().minCoeff() > kSingularPivot * dvec.cwiseAbs().maxCoeff())) return false;
  w.du_free = w.scale.cwiseProduct(w.load_free);
  ldlt_solve_in_place(w.ldlt, w.du_free);
  w.du_free = w.du_free.cwiseProduct(w.scale);
  expand_to_full(m, w.du_free, w.du_full);
  return true;
}

// Solve for the increment with the tangent factored earlier (no hinge has changed since).
void solve_with_current_factor(const SeatModel& m, SeatState& s, bool prescribed = false) {
  auto& w = s.work;
  reduce_to_free(m, w.dp_full, w.load_free);
  if (prescribed) subtract_prescribed_load(m, s);
  w.du_free = w.scale.cwiseProduct(w.load_free);
  ldlt_solve_in_place(w.ldlt, w.du_free);
  w.du_free = w.du_free.cwiseProduct(w.scale);
  expand_to_full(m, w.du_free, w.du_full);
}

// Equilibrium correction: the out-of-balance force f_ext − f_int left by round-off of earlier
// steps is removed with the current (already factored) tangent, so errors do not accumulate over
// events. The correction is a round-off-sized displacement; it is applied without event checks.
void correct_equilibrium(const SeatModel& m, SeatState& s) {
  auto& w = s.work;
  compute_internal_forces(m, s, w.work_full);
  w.work_full = s.applied_load - w.work_full;
  reduce_to_free(m, w.work_full, w.du_free);
  w.du_free = w.du_free.cwiseProduct(w.scale);
  ldlt_solve_in_place(w.ldlt, w.du_free);
  w.du_free = w.du_free.cwiseProduct(w.scale);
  expand_to_full(m, w.du_free, w.work_full);
  s.displacement += w.work_full;
  for (std::size_t e = 0; e < m.description.beams.size(); ++e) {
    const Vector12 dl = beam_local_displacement(m, static_cast<int>(e), w.work_full);
    s.beam_end_forces[e] += w.beam_tangent[e] * dl;
  }
}

}  // namespace

SeatState make_seat_state(const SeatModel& m, int event_capacity) {
  SeatState s;
  const std::size_t nb = m.description.beams.size();
  s.applied_load = Eigen::VectorXd::Zero(m.dof_count);
  s.displacement = Eigen::VectorXd::Zero(m.dof_count);
  s.support_displacement = Eigen::VectorXd::Zero(m.dof_count);
  s.beam_end_forces.assign(nb, Vector12::Zero());
  s.hinges.assign(nb, {});
  s.events.reserve(static_cast<std::size_t>(std::max(event_capacity, 0)));
  auto& w = s.work;
  w.k_free = Eigen::MatrixXd::Zero(m.free_count, m.free_count);
  w.load_free = Eigen::VectorXd::Zero(m.free_count);
  w.du_free = Eigen::VectorXd::Zero(m.free_count);
  w.scale = Eigen::VectorXd::Ones(m.free_count);
  w.du_full = Eigen::VectorXd::Zero(m.dof_count);
  w.dp_full = Eigen::VectorXd::Zero(m.dof_count);
  w.work_full = Eigen::VectorXd::Zero(m.dof_count);
  w.dc_full = Eigen::VectorXd::Zero(m.dof_count);
  w.uc_full = Eigen::VectorXd::Zero(m.dof_count);
  w.fc_full = Eigen::VectorXd::Zero(m.dof_count);
  w.ldlt = Eigen::LDLT<Eigen::MatrixXd>(m.free_count);
  w.beam_tangent.assign(nb, Matrix12::Zero());
  w.beam_mu.assign(nb, Eigen::Matrix<double, 2, 12>::Zero());
  w.flow.assign(nb, {Vector12::Zero(), Vector12::Zero()});
  w.beam_dforce.assign(nb, Vector12::Zero());
  w.beam_dmu.assign(nb, Eigen::Vector2d::Zero());
  w.suppressed.assign(nb, {false, false});
  w.tmp_free = Eigen::VectorXd::Zero(m.free_count);
  // Factor the virgin tangent once (reference for the current stiffness parameter).
  w.elastic_scale = Eigen::VectorXd::Ones(m.free_count);
  if (assemble_tangent(m, s) && solve_increment(m, s)) {
    w.elastic_ldlt = w.ldlt;
    w.elastic_scale = w.scale;
    w.tangent_current = true;
  }
  return s;
}

namespace {

SeatUpdateStatus advance(const SeatModel& m, SeatState& s, const Eigen::VectorXd& target,
                         const Eigen::VectorXd* target_support, LoadPath path) {
  if (s.collapsed) return SeatUpdateStatus::Collapsed;
  auto& w = s.work;
  const auto& d = m.description;
  const std::size_t nb = d.beams.size();
  for (auto& sp : w.suppressed) sp = {false, false};
  double done = 0.0;  // fraction of this call's load path already applied
  auto parameter_at = [&](double f) { return path.start + f * (path.end - path.start); };
  const int max_events = static_cast<int>(16 * nb) + 16;

  for (int iter = 0; iter < max_events; ++iter) {
    w.dp_full = target - s.applied_load;
    // A prescribed support increment left (floor deformation): its motion of every DOF.
    bool moving = false;
    if (target_support) {
      for (const Support& sup : d.supports)
        for (int k = 0; k < 6; ++k) {
          const int j = 6 * sup.node + k;
          w.dc_full(j) = sup.fixed[static_cast<std::size_t>(k)] ? (*target_support)(j) - s.support_displacement(j) : 0.0;
          moving = moving || w.dc_full(j) != 0.0;
        }
      if (moving) expand_prescribed(m, w.dc_full, w.uc_full);
    }
    if (w.dp_full.cwiseAbs().maxCoeff() == 0.0 && !moving) { s.parameter = path.end; return SeatUpdateStatus::Reached; }
    bool stable = true;
    if (w.tangent_current) {
      solve_with_current_factor(m, s, moving);
    } else {
      stable = assemble_tangent(m, s, moving) && solve_increment(m, s);
      // Only the all-elastic tangent is kept: a plastic hinge's flow follows its end forces, so
      // with hinges the tangent is rebuilt at every call, as before.
      w.tangent_current = stable && s.plastic_hinge_count == 0;
    }
    if (stable && moving) w.du_full += w.uc_full;  // the total increment includes the prescribed motion
    // (A prescribed motion that loads no free DOF, e.g. a rigid fitting's own, leaves nothing to test.)
    if (stable && w.elastic_ldlt.rows() == m.free_count && m.free_count > 0 && (!moving || w.load_free.squaredNorm() > 0.0)) {
      const double flex = w.load_free.dot(w.du_free);
      w.tmp_free = w.elastic_scale.cwiseProduct(w.load_free);
      ldlt_solve_in_place(w.elastic_ldlt, w.tmp_free);
      const double flex_el = w.load_free.dot(w.elastic_scale.cwiseProduct(w.tmp_free));
      if (!(flex > 0.0) || flex_el < kMinCurrentStiffness * flex) stable = false;
    }
    if (!stable) {
      s.collapsed = true;
      s.collapse_parameter = parameter_at(done);
      s.parameter = s.collapse_parameter;
      return SeatUpdateStatus::Collapsed;
    }
    correct_equilibrium(m, s);
    // Trial element increments for the whole remaining load.
    double max_rot = 0.0;
    for (int j = 3; j < m.dof_count; j += 6) max_rot = std::max(max_rot, w.du_full.segment<3>(j).cwiseAbs().maxCoeff());
    for (std::size_t e = 0; e < nb; ++e) {
      const Vector12 dl = beam_local_displacement(m, static_cast<int>(e), w.du_full);
      w.beam_dforce[e] = w.beam_tangent[e] * dl;
      w.beam_dmu[e] = w.beam_mu[e] * dl;
    }
    // Elastic unloading: the plastic hinge whose multiplier would turn most negative closes
    // (one at a time: closing one changes the others' multipliers).
    int worst_e = -1, worst_end = 0;
    double worst = -1e-9 * max_rot;
    for (std::size_t e = 0; e < nb; ++e)
      for (int end = 0; end < 2; ++end)
        if (s.hinges[e][end].status == HingeStatus::Plastic && w.beam_dmu[e](end) < worst) {
          worst = w.beam_dmu[e](end);
          worst_e = static_cast<int>(e);
          worst_end = end;
        }
    const bool unloaded = worst_e >= 0;
    if (unloaded) {
      s.hinges[worst_e][worst_end].status = HingeStatus::Elastic;
      --s.plastic_hinge_count;
      w.tangent_current = false;
      const Eigen::Vector3d f = extract_end_forces(s.beam_end_forces[worst_e], worst_end);
      push_event(s, {parameter_at(done), worst_e, worst_end, HingeEventKind::Unloaded, f(0), f(1), f(2)});
    }
    if (unloaded) continue;
    // Exact proportional stepping: smallest load fraction at which an elastic end reaches φ = 1.
    double lambda = 1.0;
    for (std::size_t e = 0; e < nb; ++e)
      for (int end = 0; end < 2; ++end) {
        if (s.hinges[e][end].status == HingeStatus::Plastic || w.suppressed[e][end]) continue;
        const double l = find_yield_crossing(capacity_of(m.beams[e]), extract_end_forces(s.beam_end_forces[e], end),
                                             extract_end_forces(w.beam_dforce[e], end));
        lambda = std::min(lambda, l);
      }
    // Apply the fraction λ of the remaining increment. The load is linear along the step, so
    // its work is exact at the mid-step load: (p + λΔp/2)·λΔu.
    s.external_work += (s.applied_load + 0.5 * lambda * w.dp_full).dot(w.du_full) * lambda;
    s.displacement += lambda * w.du_full;
    for (std::size_t e = 0; e < nb; ++e) {
      for (int end = 0; end < 2; ++end) {
        if (s.hinges[e][end].status != HingeStatus::Plastic) continue;
        const double dmu = lambda * w.beam_dmu[e](end);
        const Vector12& g = w.flow[e][end];
        const int o = 6 * end;
        s.hinges[e][end].plastic_deformation += dmu * Eigen::Vector3d(end == 0 ? -g(o) : g(o), g(o + 4), g(o + 5));
        // Dissipation −F·Gμ at mid-step forces.
        s.plastic_work -= (s.beam_end_forces[e] + 0.5 * lambda * w.beam_dforce[e]).dot(g) * dmu;
      }
      s.beam_end_forces[e] += lambda * w.beam_dforce[e];
    }
    if (lambda >= 1.0) {
      s.applied_load = target;
      if (moving)
        for (const Support& sup : d.supports)
          for (int k = 0; k < 6; ++k)
            if (sup.fixed[static_cast<std::size_t>(k)]) s.support_displacement(6 * sup.node + k) = (*target_support)(6 * sup.node + k);
      s.parameter = path.end;
      return SeatUpdateStatus::Reached;
    }
    s.applied_load += lambda * w.dp_full;
    if (moving) s.support_displacement += lambda * w.dc_full;
    done += lambda * (1.0 - done);
    s.parameter = parameter_at(done);
    // Insert every hinge that reaches the surface at this load (within round-off).
    for (std::size_t e = 0; e < nb; ++e)
      for (int end = 0; end < 2; ++end) {
        if (s.hinges[e][end].status == HingeStatus::Plastic || w.suppressed[e][end]) continue;
        const Eigen::Vector3d f = extract_end_forces(s.beam_end_forces[e], end);
        if (evaluate_yield_function(capacity_of(m.beams[e]), f) < 1.0 - 1e-12) continue;
        // Only if still loading at the new state (the same test the crossing search used).
        const Eigen::Vector3d df = extract_end_forces(w.beam_dforce[e], end);
        if (find_yield_crossing(capacity_of(m.beams[e]), f, (1.0 - lambda) * df) > 0.0) continue;
        s.hinges[e][end].status = HingeStatus::Plastic;
        ++s.plastic_hinge_count;
        w.tangent_current = false;
        push_event(s, {s.parameter, static_cast<int>(e), end, HingeEventKind::Formed, f(0), f(1), f(2)});
      }
  }
  return SeatUpdateStatus::EventLimit;
}

}  // namespace

SeatUpdateStatus advance_seat_state(const SeatModel& m, SeatState& s, const Eigen::VectorXd& target, LoadPath path) {
  return advance(m, s, target, nullptr, path);
}

SeatUpdateStatus advance_seat_state(const SeatModel& m, SeatState& s, const Eigen::VectorXd& target,
                                    const Eigen::VectorXd& target_support, LoadPath path) {
  return advance(m, s, target, &target_support, path);
}

void copy_seat_history(const SeatState& from, SeatState& to) {
  to.applied_load = from.applied_load;  // same sizes: Eigen and std::vector reuse their storage
  to.displacement = from.displacement;
  to.support_displacement = from.support_displacement;
  to.beam_end_forces = from.beam_end_forces;
  to.hinges = from.hinges;
  to.parameter = from.parameter;
  to.plastic_work = from.plastic_work;
  to.external_work = from.external_work;
  to.plastic_hinge_count = from.plastic_hinge_count;
  to.collapsed = from.collapsed;
  to.collapse_parameter = from.collapse_parameter;
  to.events = from.events;  // within the reserved capacity (the event list never grows past it)
  to.events_dropped = from.events_dropped;
  // `to`'s factor is the virgin tangent only if it was and the copied state is all elastic.
  to.work.tangent_current = to.work.tangent_current && from.plastic_hinge_count == 0;
}

std::vector<FloorReaction> compute_floor_reactions(const SeatModel& m, const SeatState& s) {
  const auto& d = m.description;
  Eigen::VectorXd fint(m.dof_count);
  compute_internal_forces(m, s, fint);
  // Reaction S = f_int − f_ext, gathered onto the primary DOFs (slave residuals go to masters).
  const Eigen::VectorXd r = fint - s.applied_load;
  Eigen::VectorXd rp = Eigen::VectorXd::Zero(m.primary_count);
  for (int j = 0; j < m.dof_count; ++j)
    for (const DofTerm& t : dof_terms_of(m, j))
      if (t.primary >= 0) rp(t.primary) += t.coef * r(j);
  std::vector<FloorReaction> out;
  for (const Support& sup : d.supports) {
    FloorReaction fr;
    fr.node = sup.node;
    for (int p = 0; p < m.primary_count; ++p)
      if (m.primary_node[p] == sup.node) {
        const int k = m.primary_component[p];
        if (!sup.fixed[k]) continue;  // free component: zero by equilibrium
        (k < 3 ? fr.force(k) : fr.moment(k - 3)) = rp(p);
      }
    out.push_back(fr);
  }
  return out;
}

Vec3 node_translation(const SeatState& s, int node) { return s.displacement.segment<3>(6 * node); }
Vec3 node_rotation(const SeatState& s, int node) { return s.displacement.segment<3>(6 * node + 3); }

}  // namespace seatsim
