#pragma once
// PLplot and OpenMPI on demand: their shared libraries (about 8 ms of start-up for every command,
// issue 8) live in two modules beside the executable, seatsim_png.so and seatsim_mpi.so
// (src/cli/plugins/), opened only by the commands that use them. The modules resolve the rest of
// seatsim from the executable, which exports its symbols (CMakeLists.txt, ENABLE_EXPORTS).
#include <cstddef>
#include <filesystem>
#include <vector>

#include "report/png_plots.hpp"
#include "sweep/mpi_sweep.hpp"

namespace seatsim::cli {

// write_png_plots(dir) from seatsim_png.so. Throws ReportError as write_png_plots does, and
// std::runtime_error (naming the module and dlerror()) when the module cannot be loaded.
PngPlotsResult write_png_plots_plugin(const std::filesystem::path& dir);

// An MpiSession (MPI_Init .. MPI_Finalize) held by seatsim_mpi.so.
class MpiPlugin {
 public:
  MpiPlugin();
  ~MpiPlugin();
  MpiPlugin(const MpiPlugin&) = delete;
  MpiPlugin& operator=(const MpiPlugin&) = delete;
  int rank() const { return session_->rank(); }
  int size() const { return session_->size(); }
  bool any(bool local) const;
  [[noreturn]] void abort(int code) const;
  // run_variants_mpi of sweep/mpi_sweep.hpp on this session.
  void run_variants(const SweepSpec& spec, const std::vector<SweepVariant>& variants,
                    const std::vector<std::size_t>& todo, const PoolOptions& options) const;

 private:
  MpiSession* session_ = nullptr;
};

}  // namespace seatsim::cli
