find_package(GTest REQUIRED)
include(GoogleTest)

# biped_test(NAME SOURCES ... LIBS ... [LABELS ...] [DISCOVER]): one GoogleTest executable per
# source file, run by ctest from the project root (so data/ paths resolve). DISCOVER registers each
# of its tests as a ctest test of its own (NAME.Suite.Test), so that `ctest -j` runs a file's long
# closed-loop tests in parallel.
# Each build folder's tests write their scratch files under it (GoogleTest's TempDir()), so two
# checkouts running the same tests at once do not share /tmp folders.
set(BIPED_TEST_TMPDIR ${CMAKE_BINARY_DIR}/test_tmp)
file(MAKE_DIRECTORY ${BIPED_TEST_TMPDIR})
biped_include_root(tests_include_root tests ${CMAKE_CURRENT_SOURCE_DIR})
function(biped_test name)
  cmake_parse_arguments(ARG "DISCOVER" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_compile_options(${name} PRIVATE ${BIPED_WARNINGS})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main Threads::Threads)
  target_include_directories(${name} PRIVATE ${tests_include_root})  # "tests/support/..."
  target_compile_definitions(${name} PRIVATE BIPED_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                            BIPED_BINARY_DIR="${CMAKE_BINARY_DIR}")
  if(ARG_DISCOVER)
    set(timeout 600)
    if(ARG_TIMEOUT)
      set(timeout ${ARG_TIMEOUT})
    endif()
    gtest_discover_tests(${name} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} TEST_PREFIX "${name}."
                         PROPERTIES TIMEOUT ${timeout} ENVIRONMENT "TEST_TMPDIR=${BIPED_TEST_TMPDIR}"
                         DISCOVERY_TIMEOUT 60)
    return()
  endif()
  add_test(NAME ${name} COMMAND ${name} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "TEST_TMPDIR=${BIPED_TEST_TMPDIR}")
  if(ARG_TIMEOUT)
    set_tests_properties(${name} PROPERTIES TIMEOUT ${ARG_TIMEOUT})
  else()
    set_tests_properties(${name} PROPERTIES TIMEOUT 600)
  endif()
  if(ARG_LABELS)
    set_tests_properties(${name} PROPERTIES LABELS "${ARG_LABELS}")
  endif()
endfunction()

foreach(sub base robot controller sim recorder replay calib plot app sweep install)
  add_subdirectory(${sub})
endforeach()
