# Types shared by the controller and the simulator (robot model, sensor frame, joint command).
biped_library(robot SOURCES robot_model.cpp terrain.cpp PUBLIC_LIBS Eigen3::Eigen)

# URDF parsing (urdfdom) into the plain RobotModel: used by the commands, the simulator and
# tests, never by the controller itself (it receives a RobotModel).
find_package(urdfdom REQUIRED)
# console_bridge (urdfdom's logger): its output is captured into biped's own error message.
find_package(console_bridge REQUIRED)
biped_library(robot_urdf SOURCES urdf_loader.cpp PUBLIC_LIBS biped::robot
              LIBS ${urdfdom_LIBRARIES} console_bridge::console_bridge)
target_include_directories(biped_robot_urdf PRIVATE ${urdfdom_INCLUDE_DIRS})
