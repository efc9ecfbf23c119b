// Entry points of the seatsim_mpi module (OpenMPI): loaded by the CLI only for `sweep --mpi`
// (cli/plugins.cpp), so that every other command starts without OpenMPI's shared libraries.
#include "sweep/mpi_sweep.hpp"

extern "C" {
seatsim::MpiSession* seatsim_mpi_open() { return new seatsim::MpiSession(); }
void seatsim_mpi_close(seatsim::MpiSession* s) { delete s; }
bool seatsim_mpi_any(const seatsim::MpiSession* s, bool local) { return s->any(local); }
void seatsim_mpi_abort(const seatsim::MpiSession* s, int code) { s->abort(code); }
void seatsim_mpi_run_variants(const seatsim::MpiSession* s, const seatsim::SweepSpec* spec,
                              const std::vector<seatsim::SweepVariant>* variants,
                              const std::vector<std::size_t>* todo, const seatsim::PoolOptions* options) {
  seatsim::run_variants_mpi(*s, *spec, *variants, *todo, *options);
}
}
