# Calibration from walk logs (biped::calib): the swing-foot force sensing (mass below the ankle
# sensor, force bias) fitted with Ceres, and the contact-detection thresholds it calls for.
# Ceres is found here only: the one folder that needs it.
find_package(Ceres REQUIRED)
biped_library(calib SOURCES admittance_tuning.cpp damping_tuning.cpp solver_log.cpp foot_sensor_fit.cpp log_calibration.cpp threshold_tuning.cpp
              PUBLIC_LIBS biped::app Eigen3::Eigen LIBS Ceres::ceres)
