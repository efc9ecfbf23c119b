// What a run reports of the seat structure: channels (named-node deflections, floor reactions,
// absorber stroke, load and energy), summary.json `seat` and model.json `seat.structure`.
#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "sim/model.hpp"
#include "sim/seat_coupling.hpp"
#include "sim/sim_data.hpp"

namespace seatsim {
namespace {

using json = nlohmann::ordered_json;

const std::string& node_name(const Model& m, int n) {
  return m.seat_structure.fe->description.nodes[static_cast<std::size_t>(n)].name;
}

json vec(const Vec3& v) { return json::array({v.x() + 0.0, v.y() + 0.0, v.z() + 0.0}); }

// Why a seat collapsed: its deflection left the small-displacement range, or its tangent is singular.
const char* collapse_reason(bool out_of_range) {
  return out_of_range ? "a deflection passed a tenth of the seat's size (beyond the small-displacement analysis)"
                      : "mechanism (singular tangent stiffness)";
}

// summary.json seat.floor_deformation: the preload as applied and what it did to the seat.
json floor_deformation_summary(const Model& m, const SeatCouplingData& sd) {
  const SeatStructureModel& ss = m.seat_structure;
  const FloorDeformationModel& fd = ss.floor_deformation;
  const FloorPreloadResult& p = sd.preload;
  json s;
  const char* kRails[2] = {"pitch", "roll"};
  for (std::size_t r = 0; r < 2; ++r) {
    const FloorRotation& rot = fd.rails[r];
    if (rot.supports.empty()) continue;
    json names = json::array();
    for (int n : rot.supports) names.push_back(node_name(m, n));
    s[kRails[r]] = {{"supports", names}, {"pivot", node_name(m, rot.supports.front())},
                    {"axis", vec(rot.axis)}, {"angle_deg", rot.angle * 180.0 / kPi}};
  }
  s["translations"] = fd.translation == FloorTranslation::exact ? "exact" : "linearized";
  s["hinges_formed"] = p.hinges_formed;
  s["plastic_hinges"] = p.plastic_hinges;
  s["hinge_events"] = p.events;  // the first entries of seat.hinge_events (phase floor_deformation)
  s["plastic_work_J"] = p.plastic_work;
  s["largest_deflection_m"] = p.largest_deflection;
  if (p.largest_node >= 0) s["largest_deflection_node"] = node_name(m, p.largest_node);
  s["largest_deflection_from_support_rigid_motion_m"] = p.largest_from_rigid;
  if (p.largest_from_rigid_node >= 0) s["largest_deflection_from_support_rigid_motion_node"] = node_name(m, p.largest_from_rigid_node);
  s["support_rigid_motion"] = {{"translation_m", vec(fd.rigid.translation)}, {"rotation_rad", vec(fd.rigid.rotation)}};
  json reactions = json::array();
  for (const FloorReaction& r : p.reactions)
    reactions.push_back({{"node", node_name(m, r.node)}, {"force_N", vec(r.force)}, {"moment_N_m", vec(r.moment)}});
  s["floor_reactions"] = reactions;
  s["floor_reactions_note"] = "floor on seat at the end of the preload, before the occupant is seated, aircraft axes";
  s["collapsed"] = p.collapsed;
  if (p.collapsed) s["collapse_reason"] = collapse_reason(p.out_of_range);
  if (p.status == SeatUpdateStatus::EventLimit) s["event_limit"] = true;
  return s;
}

}  // namespace

std::vector<std::string> seat_channel_names(const Model& m) {
  const SeatStructureModel& ss = m.seat_structure;
  const auto& o = m.sim.outputs;
  std::vector<std::string> n;
  if (ss.finite_element && o.seat)
    for (int node : ss.output_nodes)
      for (const char* c : {"_dx_m", "_dy_m", "_dz_m"}) n.push_back("seat_" + node_name(m, node) + c);
  if (ss.finite_element && o.floor_reactions)
    for (const Support& s : ss.fe->description.supports)
      for (const char* c : {"_Fx_N", "_Fy_N", "_Fz_N", "_Mx_N_m", "_My_N_m", "_Mz_N_m"})
        n.push_back("floor_reaction_" + node_name(m, s.node) + c);
  if (ss.absorber.present && o.seat)
    for (const char* c : {"ea_stroke_m", "ea_load_N", "ea_energy_J"}) n.emplace_back(c);
  return n;
}

void append_seat_channels(const Model& m, const SimData& d, std::vector<double>& row) {
  const SeatStructureModel& ss = m.seat_structure;
  const SeatCouplingData& sd = d.seat;
  const auto& o = m.sim.outputs;
  // After a collapse declared out of the small-displacement range the analysis has no valid
  // deflection or reaction: NaN (empty in plots).
  const bool valid = !sd.deflection_out_of_range;
  auto put = [&](double x) { row.push_back(valid ? x + 0.0 : std::numeric_limits<double>::quiet_NaN()); };
  if (ss.finite_element && o.seat)
    for (int node : ss.output_nodes) {
      // Deflection of the structure at the last analysis, aircraft axes (the stroke is separate).
      const Vec3 u = node_translation(*sd.fe, node);
      for (int k = 0; k < 3; ++k) put(u[k]);
    }
  if (ss.finite_element && o.floor_reactions)
    for (const FloorReaction& r : sd.reactions) {
      for (int k = 0; k < 3; ++k) put(r.force[k]);
      for (int k = 0; k < 3; ++k) put(r.moment[k]);
    }
  auto put_valid = [&](double x) { row.push_back(x + 0.0); };
  if (ss.absorber.present && o.seat) {
    put_valid(sd.stroke);
    put_valid(sd.absorber_force);
    put_valid(sd.absorber.absorbed_energy);
  }
}

json seat_summary(const Model& m, const SimData& d) {
  const SeatStructureModel& ss = m.seat_structure;
  const SeatCouplingData& sd = d.seat;
  json s;
  s["type"] = ss.finite_element ? "finite_element" : "rigid";
  if (ss.finite_element) {
    const SeatState& st = *sd.fe;
    s["coupling"] = ss.mode == SeatCouplingMode::every_step ? "every_step" : "load_increments";
    s["analyses"] = sd.analyses;
    // The fixed point of each analysis (seat_coupling.hpp): trial analyses, the most in one, those
    // that stopped at max_iterations, and the largest interface residual committed.
    s["coupling_iterations"] = sd.coupling_iterations;
    s["most_iterations"] = sd.most_iterations;
    s["unconverged_analyses"] = sd.unconverged_analyses;
    s["largest_interface_residual_m"] = sd.largest_residual;
    s["collapsed"] = sd.collapsed;
    if (sd.collapsed) s["collapse_time_s"] = sd.collapse_time;
    const char* phase = sd.preload.collapsed ? " in the floor-deformation preload" : "";
    if (sd.collapsed) s["collapse_reason"] = fmt::format("{}{}", collapse_reason(sd.deflection_out_of_range), phase);
    s["plastic_hinges"] = st.plastic_hinge_count;
    s["plastic_work_J"] = st.plastic_work;
    s["load_work_J"] = st.external_work;  // work of the occupant's loads on the structure
    json events = json::array();
    for (std::size_t k = 0; k < st.events.size(); ++k) {
      const HingeEvent& e = st.events[k];
      // The preload's events are labelled by its fraction (0 -> 1), the run's by time.
      const bool preload = k < sd.preload.events;
      json ev = preload ? json{{"phase", "floor_deformation"}, {"preload_fraction", e.parameter}} : json{{"time_s", e.parameter}};
      ev.update(json{{"kind", e.kind == HingeEventKind::Formed ? "formed" : "unloaded"},
                        {"element", e.element},
                        {"nodes", {node_name(m, ss.fe->description.beams[static_cast<std::size_t>(e.element)].node1),
                                   node_name(m, ss.fe->description.beams[static_cast<std::size_t>(e.element)].node2)}},
                        {"end", e.end},
                        {"axial_force_N", e.axial_force},
                        {"moment_y_N_m", e.moment_y},
                        {"moment_z_N_m", e.moment_z}});
      events.push_back(std::move(ev));
    }
    s["hinge_events"] = events;
    if (st.events_dropped) s["hinge_events_dropped"] = st.events_dropped;
    if (sd.event_limit_hits) s["event_limit_hits"] = sd.event_limit_hits;
    json peaks = json::array();
    for (std::size_t k = 0; k < sd.reactions.size(); ++k)
      peaks.push_back({{"node", node_name(m, sd.reactions[k].node)},
                       {"peak_force_N", sd.peak_reaction_force[k]},
                       {"peak_moment_N_m", sd.peak_reaction_moment[k]}});
    s["floor_reactions"] = peaks;
    s["floor_reactions_note"] = "floor on seat, aircraft axes, largest magnitude over the analyses";
    if (ss.floor_deformation.present) s["floor_deformation"] = floor_deformation_summary(m, sd);
  }
  if (ss.absorber.present)
    s["energy_absorber"] = {{"max_stroke_m", sd.max_stroke},
                            {"stroke_limit_m", ss.absorber.device.stroke_limit},
                            {"bottomed", sd.absorber.bottomed},
                            {"energy_J", sd.absorber.absorbed_energy}};
  return s;
}

json seat_structure_json(const Model& m) {
  const SeatDescription& d = m.seat_structure.fe->description;
  json nodes = json::array(), beams = json::array(), supports = json::array();
  for (const SeatNode& n : d.nodes) nodes.push_back({{"name", n.name}, {"position_m", vec(n.position)}});
  for (const BeamElement& b : d.beams) beams.push_back(json::array({d.nodes[static_cast<std::size_t>(b.node1)].name,
                                                                   d.nodes[static_cast<std::size_t>(b.node2)].name}));
  for (const Support& s : d.supports) supports.push_back(d.nodes[static_cast<std::size_t>(s.node)].name);
  return {{"nodes", nodes}, {"beams", beams}, {"supports", supports}};
}

}  // namespace seatsim
