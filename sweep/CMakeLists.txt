# Robustness sweeps (biped::sweep): suites of closed-loop walks expanded from case generators,
# run N at once in child processes (resumable, shardable, on Slurm), and their reports (Markdown,
# and PNGs drawn through plot/). yaml-cpp reads the suites; no OpenCV here.
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
biped_library(sweep SOURCES terrain_gen.cpp suite.cpp runner.cpp stats.cpp report.cpp slurm.cpp
              PUBLIC_LIBS biped::app biped::plot nlohmann_json::nlohmann_json LIBS yaml-cpp)
