# Plotting layer on OpenCV's drawing primitives (the only folder that links OpenCV; the public
# headers are OpenCV-free, so users of biped::plot need not see it).
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
biped_library(plot SOURCES style.cpp ticks.cpp figure.cpp series.cpp demo.cpp sweep_figures.cpp tuning_figures.cpp
              PUBLIC_LIBS biped::base LIBS ${OpenCV_LIBS})
target_include_directories(biped_plot SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})

# The figures of a walk log (`biped plot`, and `biped walk` after a walk): reads the MCAP through
# the recorder, the terrain from the scenario metadata (config), the robot from the URDF attachment.
# The walk video (walk_video.cpp) adds OpenCV's video writer (videoio, FFmpeg backend).
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
biped_library(plot_figures SOURCES walk_log.cpp walk_scene.cpp walk_figures.cpp walk_video.cpp
              PUBLIC_LIBS biped::plot biped::recorder biped::config biped::robot_urdf
              LIBS ${OpenCV_LIBS})
target_include_directories(biped_plot_figures SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
