#include "sweep/sweep_row.hpp"

#include <fmt/format.h>

#include <charconv>
#include <fstream>
#include <stdexcept>

#include "io/atomic_file.hpp"

namespace seatsim {

void flatten_json(const nlohmann::ordered_json& v, const std::string& prefix, std::map<std::string, nlohmann::json>& out) {
  if (v.is_object()) {
    for (auto it = v.begin(); it != v.end(); ++it) flatten_json(it.value(), prefix.empty() ? it.key() : prefix + "." + it.key(), out);
  } else if (v.is_array()) {
    for (std::size_t i = 0; i < v.size(); ++i) flatten_json(v[i], fmt::format("{}[{}]", prefix, i), out);
  } else {
    out[prefix] = nlohmann::json(v);
  }
}

nlohmann::json row_to_json(const SweepRow& r) {
  nlohmann::json j;
  j["index"] = r.index;
  j["seed"] = r.seed;
  j["status"] = r.status;
  j["message"] = r.message;
  j["parameters"] = nlohmann::json::object();
  for (const auto& [k, v] : r.parameters) j["parameters"][k] = v;
  j["results"] = nlohmann::json::object();
  for (const auto& [k, v] : r.results) j["results"][k] = v;
  return j;
}

SweepRow row_from_json(const nlohmann::json& j, const std::string& source) {
  auto bad = [&](const std::string& what) { return std::runtime_error(fmt::format("{}: {}", source, what)); };
  if (!j.is_object()) throw bad("not a JSON object");
  for (const char* k : {"index", "seed", "status", "message", "parameters", "results"})
    if (!j.contains(k)) throw bad(fmt::format("no `{}`", k));
  if (!j["index"].is_number_unsigned() || !j["seed"].is_number_unsigned() || !j["status"].is_string() ||
      !j["message"].is_string() || !j["parameters"].is_object() || !j["results"].is_object())
    throw bad("index, seed (whole numbers), status, message (text), parameters, results (objects) expected");
  SweepRow r;
  r.index = j["index"].get<std::size_t>();
  r.seed = j["seed"].get<std::uint64_t>();
  r.status = j["status"].get<std::string>();
  r.message = j["message"].get<std::string>();
  for (auto it = j["parameters"].begin(); it != j["parameters"].end(); ++it) r.parameters[it.key()] = it.value();
  for (auto it = j["results"].begin(); it != j["results"].end(); ++it) r.results[it.key()] = it.value();
  return r;
}

std::filesystem::path row_path(const std::filesystem::path& dir, std::size_t index) {
  return dir / "rows" / fmt::format("{:05}.json", index);
}

void write_row(const std::filesystem::path& dir, const SweepRow& row) {
  // dump() writes doubles so that parsing gives back the same double (nlohmann's Grisu2 with
  // round-trip guarantee); sweep.csv is built from these files only.
  std::filesystem::create_directories(dir / "rows");
  write_file_atomic(row_path(dir, row.index), row_to_json(row).dump() + "\n");
}

std::vector<SweepRow> read_rows(const std::filesystem::path& dir, std::size_t runs) {
  std::vector<SweepRow> rows;
  const auto folder = dir / "rows";
  if (!std::filesystem::is_directory(folder)) return rows;
  for (std::size_t i = 0; i < runs; ++i) {
    const auto p = row_path(dir, i);
    if (!std::filesystem::exists(p)) continue;
    std::ifstream in(p, std::ios::binary);
    const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
    if (j.is_discarded()) throw std::runtime_error(fmt::format("{}: not valid JSON", p.string()));
    SweepRow r = row_from_json(j, p.string());
    if (r.index != i) throw std::runtime_error(fmt::format("{}: holds run {}, expected {}", p.string(), r.index, i));
    rows.push_back(std::move(r));
  }
  return rows;
}

}  // namespace seatsim
