# Tests of the sweep folder: generators, suites, statistics, the runner (real closed-loop walks in
# child processes), reports, the Slurm scripts; and the real one-node Slurm end to end.
biped_test(sweep_terrain_gen_test SOURCES terrain_gen_test.cpp LIBS biped::sweep TIMEOUT 60)
biped_test(sweep_suite_test SOURCES suite_test.cpp LIBS biped::sweep TIMEOUT 120)
biped_test(sweep_stats_test SOURCES stats_test.cpp LIBS biped::sweep TIMEOUT 60)
biped_test(sweep_runner_test SOURCES runner_test.cpp LIBS biped::sweep TIMEOUT 300 DISCOVER)
biped_test(sweep_report_test SOURCES report_test.cpp LIBS biped::sweep TIMEOUT 60)
biped_test(sweep_slurm_test SOURCES slurm_test.cpp LIBS biped::sweep TIMEOUT 60)
# A real single-node Slurm (slurm-wlm, munge) started and stopped by the script itself.
add_test(NAME sweep_slurm_cluster_test COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_sweep_test.sh $<TARGET_FILE:biped>
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(sweep_slurm_cluster_test PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)
