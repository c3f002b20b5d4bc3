# A project outside biped that uses the installed package: find_package(biped) and link
# biped::controller (and biped::robot_urdf to read the installed URDF). Configured against a
# temporary install tree by tests/install/install_test.sh.
cmake_minimum_required(VERSION 3.25)
project(biped_consumer LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(biped 0.1 REQUIRED)

add_executable(biped_consumer main.cpp)
target_link_libraries(biped_consumer PRIVATE biped::controller biped::robot_urdf)
# The installed data folder, from the package config.
target_compile_definitions(biped_consumer PRIVATE BIPED_URDF="${BIPED_DATA_DIR}/hrp2/hrp2.urdf")
