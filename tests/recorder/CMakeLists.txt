# Recorder tests. The conformance tests run the reference MCAP readers under Node.js; install
# them first with `npm ci --prefix tests/recorder/node` (the tests fail, not skip, without them).
find_package(nlohmann_json 3 REQUIRED)
foreach(t message mcap_format mcap_writer mcap_reader mcap_doctor log_tools)
  biped_test(test_recorder_${t} SOURCES test_${t}.cpp
             LIBS biped::recorder nlohmann_json::nlohmann_json LABELS recorder TIMEOUT 120)
endforeach()
