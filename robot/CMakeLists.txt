# Types shared by the controller and the simulator (robot model, sensor frame, joint command).
biped_library(robot SOURCES robot_model.cpp terrain.cpp PUBLIC_LIBS Eigen3::Eigen)

# URDF parsing (urdfdom) into the plain RobotModel: used by the commands, the simulator and
# tests, never by the controller itself (it receives a RobotModel).
find_package(urdfdom REQUIRED)
biped_library(robot_urdf SOURCES urdf_loader.cpp PUBLIC_LIBS biped::robot LIBS ${urdfdom_LIBRARIES})
target_include_directories(biped_robot_urdf PRIVATE ${urdfdom_INCLUDE_DIRS})
