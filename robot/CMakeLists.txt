# Types shared by the controller and the simulator (robot model, sensor frame, joint command) and
# the machinery of parameter declarations (param_schema.h).
biped_library(robot SOURCES robot_model.cpp terrain.cpp param_schema.cpp PUBLIC_LIBS Eigen3::Eigen)

# URDF parsing (urdfdom) into the plain RobotModel: used by the commands, the simulator and
# tests, never by the controller itself (it receives a RobotModel).
find_package(urdfdom REQUIRED)
# console_bridge (urdfdom's logger): its output is captured into biped's own error message.
find_package(console_bridge REQUIRED)
biped_library(robot_urdf SOURCES urdf_loader.cpp PUBLIC_LIBS biped::robot
              LIBS ${urdfdom_LIBRARIES} console_bridge::console_bridge)
target_include_directories(biped_robot_urdf PRIVATE ${urdfdom_INCLUDE_DIRS})

# Installed and exported (find_package(biped) -> biped::robot, biped::robot_urdf); headers under
# include/biped/robot/. urdfdom and console_bridge are link-only dependencies of the loader.
set_target_properties(biped_robot PROPERTIES EXPORT_NAME robot)
set_target_properties(biped_robot_urdf PROPERTIES EXPORT_NAME robot_urdf)
install(TARGETS biped_robot biped_robot_urdf EXPORT bipedTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev)
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/biped/robot
        COMPONENT dev FILES_MATCHING PATTERN "*.h")
