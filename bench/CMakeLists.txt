# Benchmarks: plain timed programs (the figures come from whole closed-loop runs, which do not
# fit Google Benchmark's repeated-kernel model). One executable per benchmark, built by default,
# not registered as tests. bench/run_all.sh builds and runs them all and prints a table.
biped_include_root(bench_include_root bench ${CMAKE_CURRENT_SOURCE_DIR})
function(biped_bench name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_compile_options(${name} PRIVATE ${BIPED_WARNINGS})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  target_include_directories(${name} PRIVATE ${bench_include_root})  # "bench/bench_util.h"
endfunction()

biped_bench(bench_sim SOURCES bench_sim.cpp LIBS biped::sim biped::config biped::robot_urdf)
biped_bench(bench_controller SOURCES bench_controller.cpp LIBS biped::app)
biped_bench(bench_memory SOURCES bench_memory.cpp LIBS biped::app)
biped_bench(bench_replay SOURCES bench_replay.cpp LIBS biped::app biped::replay)
biped_bench(bench_sweep SOURCES bench_sweep.cpp LIBS biped::sweep)
biped_bench(bench_log_size SOURCES bench_log_size.cpp LIBS biped::recorder)
biped_bench(bench_tune SOURCES bench_tune.cpp LIBS biped::calib biped::app)
