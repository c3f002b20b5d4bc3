# The edge of the system: configuration and scenario loading (yaml-cpp), the log layout, the walk
# loop that connects simulator, controller and recorder, and the `biped` command (CLI11).
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)

biped_library(app SOURCES config.cpp scenario.cpp params.cpp log_schema.cpp walk_loop.cpp
              PUBLIC_LIBS biped::robot_urdf biped::sim biped::controller biped::recorder
                          yaml-cpp nlohmann_json::nlohmann_json)
target_compile_definitions(biped_app PRIVATE BIPED_DATA_DIR="${CMAKE_SOURCE_DIR}/data"
                                             BIPED_VERSION="${PROJECT_VERSION}"
                                             BIPED_GIT_REV="${BIPED_GIT_REV}")

set(BIPED_CLI_SOURCES main.cpp)
foreach(src cmd_log.cpp cmd_plot.cpp cmd_replay.cpp cmd_tune.cpp)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${src})
    list(APPEND BIPED_CLI_SOURCES ${src})
  endif()
endforeach()
add_executable(biped ${BIPED_CLI_SOURCES})
target_compile_options(biped PRIVATE ${BIPED_WARNINGS})
target_link_libraries(biped PRIVATE biped::app CLI11::CLI11)
foreach(t biped_replay biped_plot biped_calib)
  if(TARGET ${t})
    target_link_libraries(biped PRIVATE ${t})
    string(TOUPPER ${t} T)
    target_compile_definitions(biped PRIVATE HAVE_${T}=1)
  endif()
endforeach()
