# Tests of the shared robot types and the URDF loader with the
# project's HRP-2-like model.
biped_test(robot_model_test SOURCES robot_model_test.cpp LIBS biped::robot)
biped_test(urdf_loader_test SOURCES urdf_loader_test.cpp LIBS biped::robot_urdf)
