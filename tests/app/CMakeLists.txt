# Tests of the app folder: configuration and scenario loading, the parameter binders, reading a
# log back, the walk loop; and the command line (cli/) through the real binary.
foreach(t config_test scenario_test params_test param_migrations_test log_input_test main_test cmd_sweep_test
          cmd_params_test cmd_tune_test)
  biped_test(${t} SOURCES ${t}.cpp LIBS biped::app)
endforeach()
# The closed-loop tests: each walk its own ctest test, run in parallel.
biped_test(walk_loop_test SOURCES walk_loop_test.cpp LIBS biped::app DISCOVER)
# The 3D scene channels, decoded by the reference readers under Node.js (npm ci --prefix
# tests/recorder/node); one closed-loop walk.
biped_test(scene_messages_test SOURCES scene_messages_test.cpp LIBS biped::app TIMEOUT 300)

# The command line is exercised through the real binary.
add_dependencies(main_test biped)
add_dependencies(cmd_sweep_test biped)
add_dependencies(cmd_params_test biped)
add_dependencies(cmd_tune_test biped)
