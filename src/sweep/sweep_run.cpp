#include "sweep/sweep_run.hpp"

#include <fmt/format.h>

#include <exception>
#include <mutex>
#include <thread>

#include "injury/certification_limits.hpp"
#include "io/atomic_file.hpp"
#include "sim/compile_case.hpp"
#include "sim/run.hpp"

namespace seatsim {

void add_check_columns(const nlohmann::ordered_json& summary, const std::string& rule,
                       std::map<std::string, nlohmann::json>& results) {
  const CheckReport report = check_certification(nlohmann::json::parse(summary.dump()), rule);
  for (const auto& r : report.rows) {
    results["check." + r.criterion + ".status"] = std::string(status_name(r.status));
    if (r.margin) results["check." + r.criterion + ".margin_1"] = *r.margin;
  }
  results["check.overall"] = report.overall;
}

std::optional<SweepRow> run_variant(const SweepSpec& spec, const SweepVariant& v, const VariantOptions& o) {
  SweepRow row;
  row.index = v.index;
  row.seed = v.seed;
  for (std::size_t k = 0; k < spec.parameters.size(); ++k) {
    const auto& val = v.values[k];
    row.parameters[spec.parameters[k].column] = val.si ? nlohmann::json(*val.si) : nlohmann::json(val.text);
  }
  try {
    const std::string yaml = variant_case_yaml(spec, v);
    const Model model = compile_model(parse_case(yaml, fmt::format("{} run {}", spec.file, v.index)));
    RunOptions ro;
    ro.interrupt = o.interrupt;
    const RunOutput out = run_simulation(model, ro);
    if (out.status == RunStatus::interrupted) return std::nullopt;
    row.status = to_string(out.status);
    row.message = out.failure;
    flatten_json(out.summary, "", row.results);
    if (!spec.rule.empty() && out.summary.contains("injury")) add_check_columns(out.summary, spec.rule, row.results);
    if (o.keep_run) {
      const auto dir = o.sweep_dir / "runs" / fmt::format("{:05}", v.index);
      std::filesystem::create_directories(dir);
      write_file_atomic(dir / "case.yaml", yaml + "\n");
      write_outputs(out, dir);
    }
  } catch (const CaseError& e) {
    // The generated case's line numbers mean nothing to the user: keep "key.path: message".
    const std::string w = e.what();
    const auto at = e.key_path().empty() ? std::string::npos : w.find(e.key_path() + ": ");
    row.status = "error";
    row.message = at == std::string::npos ? w : w.substr(at);
  } catch (const std::exception& e) {
    row.status = "error";
    row.message = e.what();
  }
  return row;
}

void run_variants_threaded(const SweepSpec& spec, const std::vector<SweepVariant>& variants,
                           const std::vector<std::size_t>& todo, const PoolOptions& o) {
  std::atomic<std::size_t> next{0};
  std::mutex mu;
  std::exception_ptr error;
  auto stop = [&] { return o.variant.interrupt && o.variant.interrupt->load() != 0; };
  auto work = [&] {
    for (;;) {
      if (stop()) return;
      {
        std::lock_guard lock(mu);
        if (error) return;
      }
      const std::size_t k = next.fetch_add(1);
      if (k >= todo.size()) return;
      try {
        const auto row = run_variant(spec, variants[todo[k]], o.variant);
        if (!row) continue;  // interrupted: not finished
        write_row(o.variant.sweep_dir, *row);
        std::lock_guard lock(mu);
        if (o.on_row) o.on_row(*row);
      } catch (...) {
        std::lock_guard lock(mu);
        if (!error) error = std::current_exception();
      }
    }
  };
  {
    std::vector<std::jthread> pool;
    const std::size_t n = std::max<std::size_t>(1, std::min(o.jobs, todo.size()));
    for (std::size_t j = 0; j < n; ++j) pool.emplace_back(work);
  }  // jthreads join here
  if (error) std::rethrow_exception(error);
}

}  // namespace seatsim
