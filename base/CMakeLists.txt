# What every folder shares: the input error type (bad files, parameters, command line, logs:
# exit 2) and the range check that produces it. No dependencies.
biped_library(base SOURCES range_check.cpp)

set_target_properties(biped_base PROPERTIES EXPORT_NAME base)
install(TARGETS biped_base EXPORT bipedTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev)
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/biped/base
        COMPONENT dev FILES_MATCHING PATTERN "*.h")
