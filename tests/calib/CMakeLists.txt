# Calibration tests: the Ceres fit on synthetic samples with a known answer, and the calibration
# of a real recorded flat walk (app::run_walk) against the model's foot mass.
find_package(Ceres REQUIRED)  # the solver-log test writes through its logging
biped_test(calib_foot_sensor_fit_test SOURCES foot_sensor_fit_test.cpp LIBS biped::calib LABELS calib TIMEOUT 60)
biped_test(calib_log_calibration_test SOURCES log_calibration_test.cpp LIBS biped::calib LABELS calib TIMEOUT 120)
# The CLI is exercised through the real binary.
add_dependencies(calib_log_calibration_test biped)
biped_test(calib_threshold_tuning_test SOURCES threshold_tuning_test.cpp LIBS biped::calib LABELS calib TIMEOUT 180)
add_dependencies(calib_threshold_tuning_test biped)
biped_test(calib_damping_tuning_test SOURCES damping_tuning_test.cpp LIBS biped::calib biped::sim LABELS calib TIMEOUT 120)
add_dependencies(calib_damping_tuning_test biped)
biped_test(calib_admittance_tuning_test SOURCES admittance_tuning_test.cpp LIBS biped::calib biped::sim LABELS calib TIMEOUT 180)
add_dependencies(calib_admittance_tuning_test biped)
biped_test(calib_solver_log_test SOURCES solver_log_test.cpp LIBS biped::calib Ceres::ceres LABELS calib TIMEOUT 30)
