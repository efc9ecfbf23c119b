find_package(benchmark REQUIRED)
# bench/*.cpp -> bench_<file>: Google Benchmark programs timing a warmed-up state.
file(GLOB bench_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${bench_srcs})
  get_filename_component(name ${src} NAME_WE)
  add_executable(bench_${name} ${src})
  target_link_libraries(bench_${name} PRIVATE seatsim_core benchmark::benchmark benchmark::benchmark_main)
  target_compile_definitions(bench_${name} PRIVATE SEATSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
