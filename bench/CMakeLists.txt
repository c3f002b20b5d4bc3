# Benchmarks: plain timed programs (the figures come from whole closed-loop runs, which do not
# fit Google Benchmark's repeated-kernel model). One executable per benchmark, built by default,
# not registered as tests. bench/run_all.sh builds and runs them all and prints a table.
function(biped_bench name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_compile_options(${name} PRIVATE ${BIPED_WARNINGS})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
endfunction()

if(TARGET biped::sim AND TARGET biped::config)
  biped_bench(bench_sim SOURCES bench_sim.cpp LIBS biped::sim biped::config biped::robot_urdf)
endif()

if(TARGET biped::app)
  biped_bench(bench_controller SOURCES bench_controller.cpp LIBS biped::app)
  biped_bench(bench_memory SOURCES bench_memory.cpp LIBS biped::app)
  biped_bench(bench_replay SOURCES bench_replay.cpp LIBS biped::app)
  # The replay library is written in parallel: measure it once it exists.
  if(TARGET biped_replay AND EXISTS ${CMAKE_SOURCE_DIR}/replay/replay.h)
    target_link_libraries(bench_replay PRIVATE biped_replay)
    target_compile_definitions(bench_replay PRIVATE BIPED_BENCH_HAVE_REPLAY=1)
  else()
    target_compile_definitions(bench_replay PRIVATE BIPED_BENCH_HAVE_REPLAY=0)
  endif()
endif()

if(TARGET biped::sweep)
  biped_bench(bench_sweep SOURCES bench_sweep.cpp LIBS biped::sweep)
endif()
