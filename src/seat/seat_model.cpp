#include "seat/seat_model.hpp"

#include <Eigen/Dense>
#include <stdexcept>
#include <string>

namespace seatsim {
namespace {

[[noreturn]] void fail(const std::string& what) { throw std::invalid_argument("seat model: " + what); }

void check_node(const SeatDescription& d, int node, const std::string& where) {
  if (node < 0 || node >= static_cast<int>(d.nodes.size()))
    fail(where + ": node index " + std::to_string(node) + " outside 0.." + std::to_string(d.nodes.size() - 1));
}

}  // namespace

SeatModel compile_seat_model(const SeatDescription& d) {
  SeatModel m;
  m.description = d;
  const int n_nodes = static_cast<int>(d.nodes.size());
  if (n_nodes == 0) fail("no nodes");
  m.dof_count = 6 * n_nodes;
  m.node_mass.assign(n_nodes, 0.0);

  // Beams: axes, stiffness, plastic capacities, lumped mass.
  for (std::size_t e = 0; e < d.beams.size(); ++e) {
    const BeamElement& b = d.beams[e];
    const std::string where = "beam " + std::to_string(e);
    check_node(d, b.node1, where);
    check_node(d, b.node2, where);
    if (b.section < 0 || b.section >= static_cast<int>(d.sections.size())) fail(where + ": section index out of range");
    if (b.material < 0 || b.material >= static_cast<int>(d.materials.size())) fail(where + ": material index out of range");
    const Section& s = d.sections[b.section];
    const Material& mat = d.materials[b.material];
    if (!(s.area > 0 && s.second_moment_y > 0 && s.second_moment_z > 0 && s.torsion_constant > 0))
      fail(where + ": section properties must be positive");
    if (!(mat.youngs_modulus > 0 && mat.yield_strength > 0 && mat.poisson_ratio > -1 && mat.poisson_ratio < 0.5))
      fail(where + ": material needs E > 0, yield strength > 0, -1 < nu < 0.5");
    const Vec3& p1 = d.nodes[b.node1].position;
    const Vec3& p2 = d.nodes[b.node2].position;
    BeamData bd;
    bd.length = (p2 - p1).norm();
    if (!(bd.length > 0.0)) fail(where + ": zero length (nodes coincide)");
    bd.axes = compute_frame_local_axes(p1, p2, b.orientation, s.principal_angle);
    if (bd.axes.isZero()) fail(where + ": orientation vector is parallel to the element axis");
    bd.transform = expand_frame_rotation(bd.axes);
    FrameElementProperties fp{mat.youngs_modulus, shear_modulus(mat), s.area, s.second_moment_y,
                              s.second_moment_z, s.torsion_constant, bd.length};
    bd.local_stiffness = compute_frame_local_stiffness(fp);
    bd.squash_load = mat.yield_strength * s.area;
    bd.plastic_moment_y = mat.yield_strength * s.plastic_modulus_y;
    bd.plastic_moment_z = mat.yield_strength * s.plastic_modulus_z;
    bd.mass = mat.density * s.area * bd.length;
    m.node_mass[b.node1] += 0.5 * bd.mass;
    m.node_mass[b.node2] += 0.5 * bd.mass;
    m.beams.push_back(bd);
  }

  // Membranes.
  for (std::size_t e = 0; e < d.membranes.size(); ++e) {
    const MembraneElement& me = d.membranes[e];
    const std::string where = "membrane " + std::to_string(e);
    check_node(d, me.node1, where);
    check_node(d, me.node2, where);
    check_node(d, me.node3, where);
    if (me.properties < 0 || me.properties >= static_cast<int>(d.membrane_properties.size()))
      fail(where + ": properties index out of range");
    const MembraneProperties& mp = d.membrane_properties[me.properties];
    if (!(mp.youngs_modulus > 0 && mp.thickness > 0 && mp.poisson_ratio > -1 && mp.poisson_ratio < 0.5))
      fail(where + ": membrane needs E > 0, thickness > 0, -1 < nu < 0.5");
    const Vec3 &a = d.nodes[me.node1].position, &b = d.nodes[me.node2].position, &c = d.nodes[me.node3].position;
    const Matrix9 k = compute_membrane_stiffness(a, b, c, mp);
    if (k.isZero()) fail(where + ": degenerate triangle");
    m.membrane_stiffness.push_back(k);
  }

  // Rigid links: slaves may not be masters or supported, and have one master.
  std::vector<int> master_of(n_nodes, -1);
  for (std::size_t i = 0; i < d.rigid_links.size(); ++i) {
    const RigidLink& l = d.rigid_links[i];
    const std::string where = "rigid link " + std::to_string(i);
    check_node(d, l.master, where);
    check_node(d, l.slave, where);
    if (l.master == l.slave) fail(where + ": master and slave are the same node");
    if (master_of[l.slave] >= 0) fail(where + ": node " + std::to_string(l.slave) + " is slave of two links");
    master_of[l.slave] = l.master;
  }
  for (std::size_t i = 0; i < d.rigid_links.size(); ++i)
    if (master_of[d.rigid_links[i].master] >= 0)
      fail("rigid link " + std::to_string(i) + ": master is itself a slave (chains are not supported)");

  m.support_of_node.assign(n_nodes, -1);
  if (d.supports.empty()) fail("no floor attachment (supports)");
  for (std::size_t i = 0; i < d.supports.size(); ++i) {
    const Support& s = d.supports[i];
    const std::string where = "support " + std::to_string(i);
    check_node(d, s.node, where);
    if (master_of[s.node] >= 0) fail(where + ": node is the slave of a rigid link");
    if (m.support_of_node[s.node] >= 0) fail(where + ": node already has a support");
    m.support_of_node[s.node] = static_cast<int>(i);
  }
  for (int i : d.pan_nodes) check_node(d, i, "pan_nodes");
  for (int i : d.back_left_nodes) check_node(d, i, "back_left_nodes");
  for (int i : d.back_right_nodes) check_node(d, i, "back_right_nodes");

  // Interior pan nodes: touched by membranes only (no beam, support or rigid link).
  std::vector<char> on_beam(n_nodes, 0), on_membrane(n_nodes, 0), on_link(n_nodes, 0);
  for (const auto& b : d.beams) on_beam[b.node1] = on_beam[b.node2] = 1;
  for (const auto& me : d.membranes) on_membrane[me.node1] = on_membrane[me.node2] = on_membrane[me.node3] = 1;
  for (const auto& l : d.rigid_links) on_link[l.master] = on_link[l.slave] = 1;
  std::vector<int> interior_index(n_nodes, -1), boundary_index(n_nodes, -1), boundary_nodes;
  for (int i = 0; i < n_nodes; ++i) {
    if (!on_membrane[i]) continue;
    if (!on_beam[i] && !on_link[i] && m.support_of_node[i] < 0) {
      interior_index[i] = static_cast<int>(m.pan_interior_nodes.size());
      m.pan_interior_nodes.push_back(i);
    } else {
      boundary_index[i] = static_cast<int>(boundary_nodes.size());
      boundary_nodes.push_back(i);
    }
  }
  // Harmonic ties H = −L_II⁻¹ L_IB (dense: a pan has tens of nodes).
  const int ni = static_cast<int>(m.pan_interior_nodes.size()), nbd = static_cast<int>(boundary_nodes.size());
  Eigen::MatrixXd harmonic;
  if (ni > 0) {
    Eigen::MatrixXd lii = Eigen::MatrixXd::Zero(ni, ni), lib = Eigen::MatrixXd::Zero(ni, nbd);
    for (const auto& me : d.membranes) {
      const int nd[3] = {me.node1, me.node2, me.node3};
      const Eigen::Matrix3d l = compute_membrane_laplacian(d.nodes[nd[0]].position, d.nodes[nd[1]].position, d.nodes[nd[2]].position);
      for (int a = 0; a < 3; ++a) {
        if (interior_index[nd[a]] < 0) continue;
        for (int b = 0; b < 3; ++b) {
          if (interior_index[nd[b]] >= 0) lii(interior_index[nd[a]], interior_index[nd[b]]) += l(a, b);
          else lib(interior_index[nd[a]], boundary_index[nd[b]]) += l(a, b);
        }
      }
    }
    Eigen::FullPivLU<Eigen::MatrixXd> lu(lii);
    if (lu.rank() < ni) fail("pan membrane: some interior pan nodes are not connected to a frame node");
    harmonic = -lu.solve(lib);
    // Flatness check: H must reproduce the positions (linear fields), else loads lose moment balance.
    for (int i = 0; i < ni; ++i) {
      Vec3 x = Vec3::Zero();
      for (int b = 0; b < nbd; ++b) x += harmonic(i, b) * d.nodes[boundary_nodes[b]].position;
      const Vec3 xi = d.nodes[m.pan_interior_nodes[i]].position;
      if ((x - xi).norm() > 1e-9 * (1.0 + xi.norm()))
        fail("pan membrane: interior node " + std::to_string(m.pan_interior_nodes[i]) +
             " is off the harmonic interpolation of the frame nodes (the pan mesh must be flat)");
    }
  }

  // Primary DOFs: the six DOFs of every non-slave node (interior pan nodes keep only their
  // rotations as primaries; they carry no stiffness and are held unless loaded).
  std::vector<int> primary_base(n_nodes, -1);
  for (int i = 0; i < n_nodes; ++i)
    if (master_of[i] < 0) {
      primary_base[i] = m.primary_count;
      for (int k = 0; k < 6; ++k) {
        m.primary_node.push_back(i);
        m.primary_component.push_back(k);
      }
      m.primary_count += 6;
    }
  m.free_of_primary.assign(m.primary_count, -1);
  for (int p = 0; p < m.primary_count; ++p) {
    const int node = m.primary_node[p];
    const int s = m.support_of_node[node];
    const bool tied = interior_index[node] >= 0 && m.primary_component[p] < 3;
    if (!tied && (s < 0 || !d.supports[s].fixed[m.primary_component[p]])) m.free_of_primary[p] = m.free_count++;
  }

  // Full DOF -> primary terms (CSR). Non-interior nodes first, then interior nodes composed from
  // their frame nodes' terms.
  std::vector<std::vector<DofTerm>> terms(m.dof_count);
  for (int i = 0; i < n_nodes; ++i) {
    if (master_of[i] < 0) {
      for (int k = 0; k < 6; ++k) terms[6 * i + k] = {DofTerm{primary_base[i] + k, 1.0}};
      continue;
    }
    const int pm = primary_base[master_of[i]];
    const Vec3 r = d.nodes[i].position - d.nodes[master_of[i]].position;
    // u_s = u_m + θ_m × r: x: θy rz − θz ry; y: θz rx − θx rz; z: θx ry − θy rx.
    terms[6 * i + 0] = {{pm + 0, 1.0}, {pm + 4, r.z()}, {pm + 5, -r.y()}};
    terms[6 * i + 1] = {{pm + 1, 1.0}, {pm + 5, r.x()}, {pm + 3, -r.z()}};
    terms[6 * i + 2] = {{pm + 2, 1.0}, {pm + 3, r.y()}, {pm + 4, -r.x()}};
    for (int k = 3; k < 6; ++k) terms[6 * i + k] = {DofTerm{pm + k, 1.0}};
  }
  for (int i = 0; i < ni; ++i) {
    const int node = m.pan_interior_nodes[i];
    for (int k = 0; k < 3; ++k) {
      std::vector<DofTerm> t;
      for (int b = 0; b < nbd; ++b) {
        if (std::abs(harmonic(i, b)) < 1e-15) continue;
        for (const DofTerm& tb : terms[6 * boundary_nodes[b] + k]) t.push_back({tb.primary, harmonic(i, b) * tb.coef});
      }
      terms[6 * node + k] = t;
    }
  }
  m.dof_term_begin.assign(m.dof_count + 1, 0);
  for (int j = 0; j < m.dof_count; ++j) {
    m.dof_term_begin[j + 1] = m.dof_term_begin[j] + static_cast<int>(terms[j].size());
    m.dof_term_list.insert(m.dof_term_list.end(), terms[j].begin(), terms[j].end());
  }

  // Membranes are linear elastic and never change: their reduced stiffness is assembled once.
  m.membrane_free_stiffness = Eigen::MatrixXd::Zero(m.free_count, m.free_count);
  for (std::size_t e = 0; e < d.membranes.size(); ++e) {
    const MembraneElement& me = d.membranes[e];
    const int nodes[3] = {me.node1, me.node2, me.node3};
    for (int a = 0; a < 9; ++a)
      for (const DofTerm& ta : dof_terms_of(m, 6 * nodes[a / 3] + a % 3)) {
        const int fa = m.free_of_primary[ta.primary];
        if (fa < 0) continue;
        for (int b = 0; b < 9; ++b) {
          const double kab = m.membrane_stiffness[e](a, b);
          if (kab == 0.0) continue;
          for (const DofTerm& tb : dof_terms_of(m, 6 * nodes[b / 3] + b % 3)) {
            const int fb = m.free_of_primary[tb.primary];
            if (fb >= 0) m.membrane_free_stiffness(fa, fb) += ta.coef * kab * tb.coef;
          }
        }
      }
  }
  return m;
}

int find_seat_node(const SeatModel& model, const std::string& name) {
  const auto& nodes = model.description.nodes;
  for (std::size_t i = 0; i < nodes.size(); ++i)
    if (nodes[i].name == name) return static_cast<int>(i);
  return -1;
}

}  // namespace seatsim
