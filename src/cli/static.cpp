// `seatsim static CASE --load-factors 9g-forward,25.561,...`: the static strength of the case's
// finite-element seat under emergency-landing inertia load factors (14 CFR 25.561 / 23.561,
// seat/static_strength.hpp): the occupant's mass from the case times n g in one direction, applied
// on the pan, plus the frame's own inertia, raised event to event until the seat collapses.
#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "io/atomic_file.hpp"
#include "io/case.hpp"
#include "seat/seat_loads.hpp"
#include "seat/static_strength.hpp"
#include "sim/compile_case.hpp"

namespace seatsim::cli {
namespace {

using json = nlohmann::ordered_json;

struct Condition {
  std::string name;
  LoadDirection direction;
  double factor;  // g
};

constexpr std::pair<const char*, LoadDirection> kDirections[] = {
    {"forward", LoadDirection::Forward}, {"rearward", LoadDirection::Rearward}, {"sideward", LoadDirection::Sideward},
    {"upward", LoadDirection::Upward},   {"downward", LoadDirection::Downward}};

[[noreturn]] void bad(const std::string& msg) {
  fmt::print(stderr, "seatsim static: {}\n", msg);
  throw CLI::RuntimeError(kExitBadInput);
}

// "9g-forward" (a factor and a direction) or "25.561" / "23.561" (every condition of the paragraph).
std::vector<Condition> parse_conditions(const std::string& list) {
  std::vector<Condition> out;
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t end = std::min(list.find(',', start), list.size());
    const std::string tok = list.substr(start, end - start);
    start = end + 1;
    if (tok.empty()) continue;
    if (tok == "25.561" || tok == "23.561") {
      const auto& f = emergency_landing_load_factors(tok == "25.561" ? CertificationPart::Part25 : CertificationPart::Part23);
      for (const auto& [name, dir] : kDirections) {
        const double n = load_factor_for(f, dir);
        if (n > 0.0) out.push_back({fmt::format("{} {}", f.paragraph, name), dir, n});
      }
      continue;
    }
    const std::size_t dash = tok.find("g-");
    std::size_t used = 0;
    double n = 0.0;
    try {
      n = std::stod(tok.substr(0, dash), &used);
    } catch (const std::exception&) {
      used = std::string::npos;
    }
    const std::string dir = dash == std::string::npos ? "" : tok.substr(dash + 2);
    const auto* it = std::find_if(std::begin(kDirections), std::end(kDirections), [&](const auto& d) { return dir == d.first; });
    if (dash == std::string::npos || used != dash || !(n > 0.0) || it == std::end(kDirections))
      bad(fmt::format("'{}' is not a load factor: expected e.g. 9g-forward (directions forward, rearward, sideward, "
                      "upward, downward) or 25.561 / 23.561", tok));
    out.push_back({fmt::format("{}g {}", tok.substr(0, dash), dir), it->second, n});
  }
  if (out.empty()) bad("--load-factors is empty");
  return out;
}

json reactions_json(const SeatModel& fe, const std::vector<FloorReaction>& rs) {
  json a = json::array();
  for (const FloorReaction& r : rs)
    a.push_back({{"node", fe.description.nodes[static_cast<std::size_t>(r.node)].name},
                 {"force_N", {r.force.x() + 0.0, r.force.y() + 0.0, r.force.z() + 0.0}},
                 {"moment_N_m", {r.moment.x() + 0.0, r.moment.y() + 0.0, r.moment.z() + 0.0}}});
  return a;
}

}  // namespace

void add_static_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("static", "Static strength of the case's finite-element seat under emergency-landing load factors");
  static std::string case_file, factors, json_file;
  cmd->add_option("case", case_file, "Case file (YAML) with seat.type finite_element")->required();
  cmd->add_option("--load-factors", factors,
                  "Comma-separated conditions: <n>g-<forward|rearward|sideward|upward|downward>, or 25.561 / 23.561 "
                  "for every condition of 14 CFR 25.561(b)(3) / 23.561(b)(2)")
      ->required();
  cmd->add_option("--json", json_file, "Also write the results as JSON to this file");
  cmd->callback([] {
    Model m;
    try {
      m = compile_model(load_case(case_file));
    } catch (const CaseError& e) {
      fmt::print(stderr, "{}\n", e.what());
      throw CLI::RuntimeError(kExitBadInput);
    }
    if (!m.seat_structure.finite_element) bad(fmt::format("{}: seat.type is rigid; static strength needs a finite_element seat", case_file));
    const std::vector<Condition> conditions = parse_conditions(factors);
    const SeatModel& fe = *m.seat_structure.fe;
    // The occupant's inertia load on the pan: the nine-node paraboloid about the seated pelvis
    // position (the paper's cushion distribution), as fractions of the load.
    std::array<PanLoadShare, kPanLoadNodes> shares{};
    Eigen::VectorXd scratch = make_seat_load_vector(fe);
    const int used = distribute_pan_load(fe, m.posture.pelvis_position, Vec3::UnitX(), scratch, &shares);
    std::vector<OccupantLoadPoint> points;
    for (int k = 0; k < used; ++k) points.push_back({shares[static_cast<std::size_t>(k)].node, shares[static_cast<std::size_t>(k)].weight});
    const double mass = total_mass(m.occupant);
    json results = json::array();
    fmt::print("static strength of {} (occupant {:.1f} kg on the pan, frame inertia included)\n", m.name, mass);
    fmt::print("  {:<34} {:>8} {:>10} {:>8}  first hinge\n", "condition", "design g", "collapse g", "margin");
    for (const Condition& cond : conditions) {
      StaticStrengthCase sc;
      sc.name = cond.name;
      sc.direction = load_direction_vector(cond.direction);
      sc.design_load_factor = cond.factor;
      sc.occupant_mass = mass;
      sc.load_points = points;
      const StaticStrengthResult r = run_static_strength(fe, sc);
      std::string hinge = "none";
      json jh = nullptr;
      if (r.has_first_hinge) {
        const BeamElement& b = fe.description.beams[static_cast<std::size_t>(r.first_hinge.element)];
        const std::string& end_node = fe.description.nodes[static_cast<std::size_t>(r.first_hinge.end == 0 ? b.node1 : b.node2)].name;
        hinge = fmt::format("{:.2f} g, beam {} at {}", r.first_hinge.parameter, r.first_hinge.element, end_node);
        jh = {{"load_factor_g", r.first_hinge.parameter}, {"element", r.first_hinge.element}, {"node", end_node},
              {"axial_force_N", r.first_hinge.axial_force}, {"moment_y_N_m", r.first_hinge.moment_y},
              {"moment_z_N_m", r.first_hinge.moment_z}};
      }
      fmt::print("  {:<34} {:>8.2f} {:>10} {:>8}  {}\n", cond.name, cond.factor,
                 r.collapsed ? fmt::format("{:.2f}", r.collapse_load_factor) : fmt::format(">{:.0f}", r.collapse_load_factor),
                 r.collapsed ? fmt::format("{:+.2f}", r.margin_of_safety) : std::string("-"), hinge);
      if (r.design_load_reached)
        for (const FloorReaction& fr : r.reactions_at_design)
          fmt::print("      floor on seat at {:<18} F [{:9.0f} {:9.0f} {:9.0f}] N   M [{:7.1f} {:7.1f} {:7.1f}] N m\n",
                     fe.description.nodes[static_cast<std::size_t>(fr.node)].name, fr.force.x(), fr.force.y(), fr.force.z(),
                     fr.moment.x(), fr.moment.y(), fr.moment.z());
      else
        fmt::print("      collapses below the design load factor\n");
      results.push_back({{"condition", cond.name},
                         {"design_load_factor_g", cond.factor},
                         {"design_load_reached", r.design_load_reached},
                         {"collapsed", r.collapsed},
                         {"collapse_load_factor_g", r.collapse_load_factor},
                         {"margin_of_safety", r.collapsed ? json(r.margin_of_safety) : json(nullptr)},
                         {"first_hinge", jh},
                         {"floor_reactions_at_design", reactions_json(fe, r.reactions_at_design)},
                         {"floor_reactions_at_collapse", reactions_json(fe, r.reactions_at_collapse)}});
    }
    if (!json_file.empty()) {
      const json doc = {{"case", m.name},
                        {"occupant_mass_kg", mass},
                        {"load_application", "occupant inertia on the nine pan nodes nearest the seated pelvis (paraboloid weights); "
                                             "frame inertia rho A L n g; floor reactions: floor on seat, aircraft axes"},
                        {"conditions", results}};
      try {
        write_file_atomic(json_file, doc.dump(2) + "\n");
      } catch (const std::exception& e) {
        fmt::print(stderr, "seatsim static: {}\n", e.what());
        throw CLI::RuntimeError(kExitInternal);
      }
    }
  });
}

}  // namespace seatsim::cli
