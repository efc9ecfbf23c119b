#include "cli/plugins.hpp"

#include <dlfcn.h>
#include <fmt/format.h>

#include <cstdlib>
#include <stdexcept>
#include <string>
#include <system_error>

namespace seatsim::cli {
namespace plugins_detail {

// The module's file beside the running executable (/proc/self/exe: build/ in a build tree).
std::filesystem::path module_path(const char* file) {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::path(file) : exe.parent_path() / file;
}

// dlopen once per module (the handle stays open for the process: MPI must outlive its session).
// RTLD_GLOBAL: OpenMPI opens its own components, which look for libmpi's symbols globally.
void* module_symbol(const char* file, const char* symbol) {
  const std::filesystem::path path = module_path(file);
  void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_GLOBAL);
  if (!handle) throw std::runtime_error(fmt::format("cannot load {}: {}", path.string(), ::dlerror()));
  void* f = ::dlsym(handle, symbol);
  if (!f) throw std::runtime_error(fmt::format("{} has no {}: {}", path.string(), symbol, ::dlerror()));
  return f;
}

template <class F>
F* png_entry(const char* symbol) {
  return reinterpret_cast<F*>(module_symbol("seatsim_png.so", symbol));
}
template <class F>
F* mpi_entry(const char* symbol) {
  return reinterpret_cast<F*>(module_symbol("seatsim_mpi.so", symbol));
}

}  // namespace plugins_detail

PngPlotsResult write_png_plots_plugin(const std::filesystem::path& dir) {
  using Fn = void(const std::filesystem::path*, PngPlotsResult*);
  static Fn* const f = plugins_detail::png_entry<Fn>("seatsim_png_write_plots");
  PngPlotsResult r;
  f(&dir, &r);
  return r;
}

MpiPlugin::MpiPlugin() {
  using Fn = MpiSession*();
  session_ = plugins_detail::mpi_entry<Fn>("seatsim_mpi_open")();
}

MpiPlugin::~MpiPlugin() {
  using Fn = void(MpiSession*);
  plugins_detail::mpi_entry<Fn>("seatsim_mpi_close")(session_);
}

bool MpiPlugin::any(bool local) const {
  using Fn = bool(const MpiSession*, bool);
  return plugins_detail::mpi_entry<Fn>("seatsim_mpi_any")(session_, local);
}

void MpiPlugin::abort(int code) const {
  using Fn = void(const MpiSession*, int);
  plugins_detail::mpi_entry<Fn>("seatsim_mpi_abort")(session_, code);
  std::abort();  // MPI_Abort does not return
}

void MpiPlugin::run_variants(const SweepSpec& spec, const std::vector<SweepVariant>& variants,
                             const std::vector<std::size_t>& todo, const PoolOptions& options) const {
  using Fn = void(const MpiSession*, const SweepSpec*, const std::vector<SweepVariant>*,
                  const std::vector<std::size_t>*, const PoolOptions*);
  plugins_detail::mpi_entry<Fn>("seatsim_mpi_run_variants")(session_, &spec, &variants, &todo, &options);
}

}  // namespace seatsim::cli
