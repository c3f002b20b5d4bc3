# Controller tests: one executable per source file of controller/.

# Kinematics is cross-checked against orocos KDL + kdl_parser (tests only). kdl_parser's CMake
# config needs ROS outside ROS, so its library is found directly.
find_package(orocos_kdl REQUIRED)
find_package(urdfdom REQUIRED)
find_library(KDL_PARSER_LIB kdl_parser REQUIRED)
find_library(TINYXML2_LIB tinyxml2 REQUIRED)
find_path(KDL_PARSER_INCLUDE_DIR kdl_parser.hpp PATHS /usr/include/kdl_parser REQUIRED)
find_path(TINYXML_INCLUDE_DIR tinyxml.h REQUIRED)

biped_test(kinematics_test SOURCES kinematics_test.cpp
           LIBS biped::controller biped::robot_urdf ${KDL_PARSER_LIB} ${orocos_kdl_LIBRARIES}
                ${TINYXML2_LIB} ${urdfdom_LIBRARIES})
# kdl_parser.hpp includes <kdl_parser/visibility_control.hpp>, <tinyxml.h>, <tinyxml2.h>, <urdf_model/...>.
target_include_directories(kinematics_test SYSTEM PRIVATE ${KDL_PARSER_INCLUDE_DIR} ${TINYXML_INCLUDE_DIR}
                           ${orocos_kdl_INCLUDE_DIRS} ${urdfdom_INCLUDE_DIRS})

# Tests of the other controller sources. The components of the walking controller
# (walk_schedule ... foot_rolling) are fed hand-made inputs (component_inputs.h), no simulator.
foreach(src pattern_generator support_polygon swing_trajectory foot_admittance contact_detector attitude_estimator
            walk_schedule foot_geometry state_estimator pattern_planner reactive_swing stabilizer terrain_adaptation
            foot_rolling)
  biped_test(${src}_test SOURCES ${src}_test.cpp LIBS biped::controller biped::robot_urdf)
endforeach()

# The walking controller is exercised with sensor frames from the real simulator (tests only).
biped_test(walking_controller_test SOURCES walking_controller_test.cpp
           LIBS biped::controller biped::robot_urdf biped::sim)
biped_test(walking_params_test SOURCES walking_params_test.cpp LIBS biped::controller)
