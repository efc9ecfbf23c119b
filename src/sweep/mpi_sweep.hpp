#pragma once
// Sweeps across machines with MPI (OpenMPI from Debian): rank 0 hands out run indices one at a
// time to the worker ranks as they ask (dynamic load balance: runs differ in cost), receives each
// finished row as JSON text and writes it to rows/NNNNN.json; the workers run the variants with
// the same run_variant as the thread pool, so sweep.csv does not depend on the rank count.
#include <cstddef>
#include <vector>

#include "sweep/sweep_run.hpp"

namespace seatsim {

// MPI_Init on construction (if not yet initialised), MPI_Finalize on destruction.
class MpiSession {
 public:
  MpiSession();
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }
  // True when any rank passed `local` true (MPI_Allreduce with logical or).
  bool any(bool local) const;
  // MPI_Abort on MPI_COMM_WORLD: ends every rank (after an internal error on one of them).
  [[noreturn]] void abort(int code) const;

 private:
  int rank_ = 0, size_ = 1;
  bool owner_ = false;
};

// Rank 0: dispatches `todo` to ranks 1..size-1 and records their rows (options.on_row called on
// rank 0 after each row is on disk); stops handing out work once *interrupt is set and returns
// when every worker has stopped. Other ranks: run what rank 0 sends until told to stop.
// Needs size >= 2.
void run_variants_mpi(const MpiSession& mpi, const SweepSpec& spec, const std::vector<SweepVariant>& variants,
                      const std::vector<std::size_t>& todo, const PoolOptions& options);

}  // namespace seatsim
