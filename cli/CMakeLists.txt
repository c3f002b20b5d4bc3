# The `biped` command (CLI11): the top of the layering, above app/, replay/, calib/, plot/ and
# sweep/, each of which it links directly.
find_package(CLI11 REQUIRED)

add_executable(biped main.cpp cmd_log.cpp cmd_plot.cpp cmd_replay.cpp cmd_calib.cpp cmd_sweep.cpp cmd_params.cpp cmd_tune.cpp)
target_compile_options(biped PRIVATE ${BIPED_WARNINGS})
biped_include_root(cli_include_root cli ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(biped PRIVATE ${cli_include_root})  # "cli/commands.h"
target_link_libraries(biped PRIVATE biped::app CLI11::CLI11 biped::replay biped::plot_figures biped::plot
                                    biped::calib biped::sweep)
# The binary stays at build/app/biped, where the README, docs, scripts and tests expect it.
set_target_properties(biped PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/app)

# Installed: PREFIX/bin/biped, reading PREFIX/share/biped/data (see app/CMakeLists.txt).
install(TARGETS biped RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
