# Replay tests: record real walks (app::run_walk, or the `biped` binary), replay them, tamper
# with them, kill a recording walk. The crash test runs the reference MCAP reader under Node.js
# (install it with `npm ci --prefix tests/recorder/node`).
find_package(nlohmann_json 3 REQUIRED)
biped_test(replay_test SOURCES replay_test.cpp LIBS biped::replay LABELS replay TIMEOUT 120)
biped_test(replay_crash_test SOURCES crash_test.cpp LIBS biped::replay nlohmann_json::nlohmann_json LABELS replay TIMEOUT 120)
# Both run the CLI binary.
add_dependencies(replay_test biped)
add_dependencies(replay_crash_test biped)
