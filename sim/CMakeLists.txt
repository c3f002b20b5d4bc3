# The ODE simulation: world, bodies and servos built from the RobotModel, terrain, sensors.
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
biped_library(sim SOURCES simulation.cpp terrain.cpp sim_params.cpp tree_stepper.cpp
              PUBLIC_LIBS biped::robot PkgConfig::ODE)
