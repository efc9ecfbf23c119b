# The sweep module (src/sweep): parameter sweeps and Monte Carlo on threads and, with OpenMPI
# from Debian (openmpi-bin, libopenmpi-dev), across ranks. Included from the root CMakeLists.
# Only the MPI C API is used (the C++ bindings are deprecated since MPI 2.2), through the CXX
# component so that the project needs no C compiler; MPI_CXX_SKIP_MPICXX leaves the bindings out.
set(MPI_CXX_SKIP_MPICXX ON)
find_package(MPI REQUIRED COMPONENTS CXX)
seatsim_module(sweep DEPS seatsim_sim seatsim_injury seatsim_report seatsim_io MPI::MPI_CXX
               yaml-cpp nlohmann_json::nlohmann_json fmt::fmt)
