# The walking controller: pure computation on Eigen and the shared robot types (no files, no
# urdfdom, no ODE).
biped_library(controller SOURCES kinematics.cpp pattern_generator.cpp support_polygon.cpp swing_trajectory.cpp
                                 foot_admittance.cpp contact_detector.cpp attitude_estimator.cpp walking_params.cpp walk_schedule.cpp foot_geometry.cpp state_estimator.cpp
                                 pattern_planner.cpp reactive_swing.cpp terrain_adaptation.cpp stabilizer.cpp
                                 foot_rolling.cpp walking_controller.cpp
              PUBLIC_LIBS biped::robot)

# Installed and exported (find_package(biped) -> biped::controller); headers under
# include/biped/controller/.
set_target_properties(biped_controller PROPERTIES EXPORT_NAME controller)
install(TARGETS biped_controller EXPORT bipedTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev)
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/biped/controller
        COMPONENT dev FILES_MATCHING PATTERN "*.h")
