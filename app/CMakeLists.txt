# The edge of the system: configuration and scenario loading (yaml-cpp), the log layout, and the walk
# loop that connects simulator, controller and recorder. The `biped` command is in cli/.
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)

# Configuration and scenarios only (yaml-cpp): what plots and tools need to read a log's metadata.
biped_library(config SOURCES config.cpp scenario.cpp PUBLIC_LIBS biped::robot yaml-cpp)
target_compile_definitions(biped_config PRIVATE BIPED_DATA_DIR="${CMAKE_SOURCE_DIR}/data")

# Parameter binding, log layout and the walk loop: simulator + controller + recorder.
biped_library(app SOURCES params.cpp param_migrations.cpp log_schema.cpp log_input.cpp scene_messages.cpp walk_loop.cpp
              PUBLIC_LIBS biped::config biped::robot_urdf biped::sim biped::controller biped::recorder
                          nlohmann_json::nlohmann_json)
target_compile_definitions(biped_app PRIVATE BIPED_VERSION="${PROJECT_VERSION}"
                                             BIPED_GIT_REV="${BIPED_GIT_REV}")

# The installed `biped` (cli/) reads PREFIX/share/biped/data (installed by the root
# CMakeLists.txt): project_data_dir() looks there, relative to the executable, before the
# source tree's data/ compiled in above, so that an installed binary never reads the source tree.
file(RELATIVE_PATH BIPED_INSTALL_DATA_REL "/prefix/${CMAKE_INSTALL_BINDIR}"
     "/prefix/${CMAKE_INSTALL_DATADIR}/biped/data")
target_compile_definitions(biped_config PRIVATE BIPED_INSTALL_DATA_REL="${BIPED_INSTALL_DATA_REL}")
