#pragma once
// The finite-element seat: what the user describes (SeatDescription: nodes, beams, membranes,
// rigid links, floor attachments, materials, sections) and what compile_seat_model derives from
// it once (element lengths, axes, stiffness matrices, plastic capacities, the DOF map of the
// constraints). SeatModel is const during a run; everything that changes is in SeatState
// (seat_analysis.hpp). Global frame: the aircraft axes of the paper (X forward, Y left, Z up).
// DOF order per node: ux uy uz (m), rx ry rz (rad); global DOF index = 6 node + k.
//
// Constraints, all through one DOF map (full DOF = Σ coef · primary DOF):
//  - rigid links (slave moves with its master as a rigid body);
//  - interior pan nodes (nodes that only membranes touch): their translations are the harmonic
//    interpolation of the translations of the other pan nodes (the frame), u_i = Σ H_ib u_b,
//    H = −L_II⁻¹ L_IB from the pan's discrete Laplacian. By reciprocity a load on an interior
//    node reaches the frame as Hᵀ f: the reactions of a uniformly tensioned membrane on a frame
//    that holds it, with force and moment preserved exactly for a flat pan (H reproduces linear
//    fields; compile checks it). The membrane's in-plane stiffness still acts (diaphragm).
//    Not modelled: the sag of the pan between frame members (the cushion's compliance is in the
//    cushion model) and the pan's pretension forces on the frame.
#include <Eigen/Core>
#include <array>
#include <span>
#include <string>
#include <vector>

#include "math/types.hpp"
#include "seat/frame_element.hpp"
#include "seat/membrane_element.hpp"
#include "seat/section.hpp"

namespace seatsim {

struct SeatNode {
  std::string name;   // for output of "seat deflections at critical points" (paper, output 7)
  Vec3 position;      // m, aircraft frame
};

struct BeamElement {
  int node1 = 0, node2 = 0;
  int section = 0;    // index into SeatDescription::sections
  int material = 0;   // index into SeatDescription::materials
  Vec3 orientation = Vec3::UnitZ();  // any vector in the local x–y plane, not along the axis
};

struct MembraneElement {
  int node1 = 0, node2 = 0, node3 = 0;
  int properties = 0; // index into SeatDescription::membrane_properties
};

// Rigid link (master–slave): the slave node moves with the master as a rigid body,
// u_s = u_m + θ_m × (x_s − x_m), θ_s = θ_m. Example: the seat-back crossmember of the paper.
struct RigidLink {
  int master = 0, slave = 0;
};

// Floor attachment: fixed[k] = true holds DOF k (ux uy uz rx ry rz) at zero displacement.
struct Support {
  int node = 0;
  std::array<bool, 6> fixed{true, true, true, true, true, true};
};

struct SeatDescription {
  std::vector<SeatNode> nodes;
  std::vector<Material> materials;
  std::vector<Section> sections;
  std::vector<BeamElement> beams;
  std::vector<MembraneProperties> membrane_properties;
  std::vector<MembraneElement> membranes;
  std::vector<RigidLink> rigid_links;
  std::vector<Support> supports;
  std::vector<int> pan_nodes;         // nodes over which the cushion load is spread (paper: nine of them)
  std::vector<int> back_left_nodes;   // nodes of the left back side member, bottom to top
  std::vector<int> back_right_nodes;  // nodes of the right back side member, bottom to top
};

// One term of a constrained DOF: displacement of a full DOF = Σ coef · primary DOF.
struct DofTerm {
  int primary = -1;
  double coef = 0.0;
};

struct BeamData {
  double length = 0.0;          // m
  Mat3 axes = Mat3::Zero();     // rows: local x, y, z in global coordinates
  Matrix12 transform;           // global -> local, diag(axes x 4)
  Matrix12 local_stiffness;     // elastic, local DOF order (frame_element.hpp)
  double squash_load = 0.0;     // Np = σy A, N
  double plastic_moment_y = 0.0;  // Mpy = σy Zy, N m
  double plastic_moment_z = 0.0;  // Mpz = σy Zz, N m
  double mass = 0.0;            // ρ A L, kg
};

struct SeatModel {
  SeatDescription description;
  std::vector<BeamData> beams;
  std::vector<Matrix9> membrane_stiffness;      // global 9 x 9 per membrane, N/m
  std::vector<double> node_mass;                // lumped structural mass per node, kg
  int dof_count = 0;                            // 6 · nodes
  int primary_count = 0;                        // DOFs of non-slave nodes
  int free_count = 0;                           // primary DOFs not held by a support
  std::vector<int> dof_term_begin;              // (dof_count + 1) CSR offsets into dof_term_list
  std::vector<DofTerm> dof_term_list;           // terms of every full DOF
  std::vector<int> pan_interior_nodes;          // membrane-only nodes tied to the frame
  std::vector<int> free_of_primary;             // free index, or -1 if supported
  std::vector<int> primary_node;                // node owning each primary DOF
  std::vector<int> primary_component;           // 0..5 within that node
  std::vector<int> support_of_node;             // index into supports, or -1
  Eigen::MatrixXd membrane_free_stiffness;      // (free x free) membranes on the free DOFs (constant), N/m
};

// Terms of one full DOF: u_j = Σ coef · u_primary (supported primaries are zero).
inline std::span<const DofTerm> dof_terms_of(const SeatModel& m, int dof) {
  return {m.dof_term_list.data() + m.dof_term_begin[dof],
          static_cast<std::size_t>(m.dof_term_begin[dof + 1] - m.dof_term_begin[dof])};
}

// Derives everything above and checks the description; throws std::invalid_argument naming
// the offending item (index, what was found, what was expected).
SeatModel compile_seat_model(const SeatDescription& description);

// Index of the node with this name, or -1.
int find_seat_node(const SeatModel& model, const std::string& name);

}  // namespace seatsim
