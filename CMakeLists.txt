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
function(biped_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;PUBLIC_LIBS" ${ARGN})
  add_library(biped_${name} STATIC ${ARG_SOURCES})
  add_library(biped::${name} ALIAS biped_${name})
  target_include_directories(biped_${name} PUBLIC ${CMAKE_SOURCE_DIR})
  target_compile_options(biped_${name} PRIVATE ${BIPED_WARNINGS})
  target_link_libraries(biped_${name} PUBLIC ${ARG_PUBLIC_LIBS} PRIVATE ${ARG_LIBS})
endfunction()

enable_testing()
add_subdirectory(robot)
add_subdirectory(controller)
add_subdirectory(sim)
add_subdirectory(recorder)
add_subdirectory(replay)
add_subdirectory(calib)
add_subdirectory(plot)
add_subdirectory(app)
add_subdirectory(sweep)
add_subdirectory(tests)
add_subdirectory(bench)
