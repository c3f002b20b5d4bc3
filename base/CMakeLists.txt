# What every folder shares: the input error type (bad files, parameters, command line, logs:
# exit 2), the range check that produces it and the machinery of parameter declarations
# (param_schema.h: each parameter struct lists its keys, units, ranges and docs once). No dependencies.
biped_library(base SOURCES range_check.cpp param_schema.cpp)

set_target_properties(biped_base PROPERTIES EXPORT_NAME base)
install(TARGETS biped_base EXPORT bipedTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev)
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/biped/base
        COMPONENT dev FILES_MATCHING PATTERN "*.h")
