// Parses a URDF (through urdfdom) into a RobotModel and checks that it is a model this
// project can drive: the 30 actuated joints of kJointNames, the sensor and sole frames.
#pragma once

#include <string>

#include "robot/robot_model.h"

namespace biped {

/// Loads and validates a URDF file. Throws InputError naming the file and what is wrong.
RobotModel load_urdf_file(const std::string& path);

/// Parses URDF text; `source_name` names it in error messages (a file path, or "log attachment").
RobotModel parse_urdf(const std::string& xml, const std::string& source_name);

}  // namespace biped
