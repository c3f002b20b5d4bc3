biped_test(simulation_test SOURCES simulation_test.cpp LIBS biped::sim biped::robot_urdf)
biped_test(terrain_test SOURCES terrain_test.cpp LIBS biped::sim)
biped_test(tree_stepper_test SOURCES tree_stepper_test.cpp LIBS biped::sim)
