# recorder: MCAP writer/reader (zstd chunks, zlib CRC-32, ros1msg schemas), message layouts and log tools.
# Knows message layouts, not controllers: depends on the shared robot types only.
find_package(zstd CONFIG QUIET)
if(TARGET zstd::libzstd_shared)
  set(BIPED_ZSTD zstd::libzstd_shared)
elseif(TARGET zstd::libzstd_static)
  set(BIPED_ZSTD zstd::libzstd_static)
else()
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(BIPED_ZSTD_PC REQUIRED IMPORTED_TARGET libzstd)
  set(BIPED_ZSTD PkgConfig::BIPED_ZSTD_PC)
endif()
find_package(nlohmann_json 3 REQUIRED)
find_package(ZLIB REQUIRED)

biped_library(recorder SOURCES message.cpp ros1_tf.cpp mcap_format.cpp mcap_writer.cpp mcap_reader.cpp mcap_doctor.cpp log_tools.cpp
              LIBS ${BIPED_ZSTD} ZLIB::ZLIB nlohmann_json::nlohmann_json PUBLIC_LIBS biped::base)
