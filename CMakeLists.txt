cmake_minimum_required(VERSION 3.25)
project(biped VERSION 0.1.0 LANGUAGES CXX C)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# Release without -ffast-math: bit-exact replay needs IEEE semantics (see notes/architecture.md).
set(CMAKE_CXX_FLAGS_RELEASE "-O2")

option(BIPED_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(BIPED_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Warnings apply to project code only (targets created below through biped_library).
set(BIPED_WARNINGS -Wall -Wextra)

# Install layout (cmake --install, CPack): PREFIX/bin/biped, PREFIX/share/biped/data, the
# exported libraries with their headers under PREFIX/include/biped (see "Install" below).
include(GNUInstallDirs)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)

# The build identity recorded in every log (replay warns when a log comes from another build).
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE BIPED_GIT_REV OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT BIPED_GIT_REV)
  set(BIPED_GIT_REV "unknown")
endif()
# A new commit re-runs this configuration at the next build, so that an incremental build does
# not record the revision it was first configured at.
if(EXISTS "${CMAKE_SOURCE_DIR}/.git/HEAD")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/.git/HEAD")
  file(READ "${CMAKE_SOURCE_DIR}/.git/HEAD" BIPED_GIT_HEAD)
  if(BIPED_GIT_HEAD MATCHES "^ref: ([^\n]+)")
    string(STRIP "${CMAKE_MATCH_1}" BIPED_GIT_REF)
    if(EXISTS "${CMAKE_SOURCE_DIR}/.git/${BIPED_GIT_REF}")
      set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/.git/${BIPED_GIT_REF}")
    endif()
  endif()
endif()

# biped_library(NAME SOURCES ... LIBS ...): one library per folder, exported as biped::NAME.
# A library of the folder it is declared in. Its headers are included as "<folder>/<file>.h",
# through an include folder of its own (build/include/<name>/<folder> links to the source
# folder): a target sees the headers of its own folder and of the libraries it links, nothing
# else, so a dependency that is not declared does not compile.
# The include folder build/include/<link_name>/<folder> -> the source folder `source_dir`.
function(biped_include_root out link_name source_dir)
  get_filename_component(folder ${source_dir} NAME)
  set(root ${CMAKE_BINARY_DIR}/include/${link_name})
  file(MAKE_DIRECTORY ${root})
  if(NOT EXISTS ${root}/${folder})
    file(CREATE_LINK ${source_dir} ${root}/${folder} SYMBOLIC)
  endif()
  set(${out} ${root} PARENT_SCOPE)
endfunction()

function(biped_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;PUBLIC_LIBS" ${ARGN})
  add_library(biped_${name} STATIC ${ARG_SOURCES})
  add_library(biped::${name} ALIAS biped_${name})
  biped_include_root(include_root ${name} ${CMAKE_CURRENT_SOURCE_DIR})
  target_include_directories(biped_${name} PUBLIC $<BUILD_INTERFACE:${include_root}>
                                                  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/biped>)
  target_compile_options(biped_${name} PRIVATE ${BIPED_WARNINGS})
  target_link_libraries(biped_${name} PUBLIC ${ARG_PUBLIC_LIBS} PRIVATE ${ARG_LIBS})
endfunction()

enable_testing()
add_subdirectory(base)
add_subdirectory(robot)
add_subdirectory(controller)
add_subdirectory(sim)
add_subdirectory(recorder)
add_subdirectory(replay)
add_subdirectory(calib)
add_subdirectory(plot)
add_subdirectory(app)
add_subdirectory(sweep)
add_subdirectory(cli)
add_subdirectory(tests)
add_subdirectory(bench)

# ---- Install ------------------------------------------------------------------------------------
# The `biped` command (cli/) and the data it reads at run time; the libraries another project can
# link through find_package(biped): biped::robot, biped::robot_urdf and biped::controller (their
# headers under include/biped/<folder>/, so that "controller/walking_controller.h" resolves as in
# the source tree). Tests and benchmarks are not installed.
foreach(dir params scenarios hrp2 suites foxglove)
  if(EXISTS ${CMAKE_SOURCE_DIR}/data/${dir})
    install(DIRECTORY data/${dir} DESTINATION ${CMAKE_INSTALL_DATADIR}/biped/data COMPONENT runtime
            PATTERN "*.py" EXCLUDE)
  endif()
endforeach()

set(BIPED_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/biped)
install(EXPORT bipedTargets NAMESPACE biped:: DESTINATION ${BIPED_CMAKE_DIR} COMPONENT dev)
include(CMakePackageConfigHelpers)
set(BIPED_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/biped/data)
configure_package_config_file(cmake/bipedConfig.cmake.in ${CMAKE_BINARY_DIR}/bipedConfig.cmake
                              INSTALL_DESTINATION ${BIPED_CMAKE_DIR} PATH_VARS BIPED_INSTALL_DATADIR)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/bipedConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/bipedConfig.cmake ${CMAKE_BINARY_DIR}/bipedConfigVersion.cmake
        DESTINATION ${BIPED_CMAKE_DIR} COMPONENT dev)

# ---- Debian package (cpack -G DEB, or `cmake --build . --target package`) ----------------------
# biped_<version>_amd64.deb installing under /usr; its Depends are computed by dpkg-shlibdeps from
# the shared libraries the installed binary links (ODE, yaml-cpp, urdfdom, zstd, OpenCV, Ceres...).
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME biped)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR "biped")
set(CPACK_PACKAGE_CONTACT "biped maintainers <biped@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Biped walking controller with ODE simulation, MCAP logs and tools")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES TRUE)  # the executable only (CMake strips no static library)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_ARCHITECTURE amd64)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# The static libraries, headers and CMake package in the same package need these to be used.
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "libeigen3-dev, liburdfdom-dev, cmake")
set(CPACK_SOURCE_IGNORE_FILES "/\\.git/;/build[^/]*/")
include(CPack)
