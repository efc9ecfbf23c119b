#include "sweep/mpi_sweep.hpp"

#include <mpi.h>

#include <chrono>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <thread>

namespace seatsim {
namespace {
constexpr int kTagResult = 1;  // worker -> 0: a row as JSON text ("" when there is none)
constexpr int kTagWork = 2;    // 0 -> worker: one run index (unsigned long long)
constexpr int kTagStop = 3;    // 0 -> worker: no more work
}  // namespace

MpiSession::MpiSession() {
  int initialised = 0;
  MPI_Initialized(&initialised);
  if (!initialised) {
    MPI_Init(nullptr, nullptr);
    owner_ = true;
  }
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiSession::~MpiSession() {
  if (owner_) MPI_Finalize();
}

bool MpiSession::any(bool local) const {
  int in = local ? 1 : 0, out = 0;
  MPI_Allreduce(&in, &out, 1, MPI_INT, MPI_LOR, MPI_COMM_WORLD);
  return out != 0;
}

void MpiSession::abort(int code) const {
  MPI_Abort(MPI_COMM_WORLD, code);
  std::_Exit(code);  // MPI_Abort does not return; this tells the compiler so
}

void run_variants_mpi(const MpiSession& mpi, const SweepSpec& spec, const std::vector<SweepVariant>& variants,
                      const std::vector<std::size_t>& todo, const PoolOptions& o) {
  if (mpi.size() < 2) throw std::logic_error("run_variants_mpi needs at least two ranks");
  auto interrupted = [&] { return o.variant.interrupt && o.variant.interrupt->load() != 0; };
  if (mpi.rank() == 0) {
    std::size_t next = 0;
    int active = mpi.size() - 1;
    while (active > 0) {
      // Poll rather than block: OpenMPI's blocking wait spins a core the workers need, and a
      // poll lets a SIGINT/SIGTERM stop the hand-out at once.
      int ready = 0;
      MPI_Status st;
      MPI_Iprobe(MPI_ANY_SOURCE, kTagResult, MPI_COMM_WORLD, &ready, &st);
      if (!ready) {
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
        continue;
      }
      int count = 0;
      MPI_Get_count(&st, MPI_CHAR, &count);
      std::string text(static_cast<std::size_t>(count), '\0');
      MPI_Recv(text.data(), count, MPI_CHAR, st.MPI_SOURCE, kTagResult, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      if (!text.empty()) {
        const SweepRow row = row_from_json(nlohmann::json::parse(text), "row from rank " + std::to_string(st.MPI_SOURCE));
        write_row(o.variant.sweep_dir, row);
        if (o.on_row) o.on_row(row);
      }
      if (next < todo.size() && !interrupted()) {
        unsigned long long index = todo[next++];
        MPI_Send(&index, 1, MPI_UNSIGNED_LONG_LONG, st.MPI_SOURCE, kTagWork, MPI_COMM_WORLD);
      } else {
        MPI_Send(nullptr, 0, MPI_UNSIGNED_LONG_LONG, st.MPI_SOURCE, kTagStop, MPI_COMM_WORLD);
        --active;
      }
    }
    return;
  }
  std::string result;  // empty: the first request, or an interrupted run
  for (;;) {
    MPI_Send(result.data(), static_cast<int>(result.size()), MPI_CHAR, 0, kTagResult, MPI_COMM_WORLD);
    MPI_Status st;
    unsigned long long index = 0;
    MPI_Recv(&index, 1, MPI_UNSIGNED_LONG_LONG, 0, MPI_ANY_TAG, MPI_COMM_WORLD, &st);
    if (st.MPI_TAG == kTagStop) return;
    const auto row = run_variant(spec, variants.at(static_cast<std::size_t>(index)), o.variant);
    result = row ? row_to_json(*row).dump() : std::string();
  }
}

}  // namespace seatsim
