# Tests of the app folder: configuration and scenario loading, and (once they exist) the
# parameter binders, the walk loop and the run summary.
if(TARGET biped::app)
  foreach(t config_test scenario_test params_test log_input_test summary_test main_test cmd_sweep_test)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${t}.cpp)
      biped_test(${t} SOURCES ${t}.cpp LIBS biped::app)
    endif()
  endforeach()
  # The closed-loop tests: each walk its own ctest test, run in parallel.
  biped_test(walk_loop_test SOURCES walk_loop_test.cpp LIBS biped::app DISCOVER)
  # The 3D scene channels, decoded by the reference readers under Node.js (npm ci --prefix
  # tests/recorder/node); one closed-loop walk.
  biped_test(scene_messages_test SOURCES scene_messages_test.cpp LIBS biped::app TIMEOUT 300)
endif()

# The command line is exercised through the real binary.
if(TARGET main_test)
  add_dependencies(main_test biped)
endif()
if(TARGET cmd_sweep_test)
  add_dependencies(cmd_sweep_test biped)
endif()
