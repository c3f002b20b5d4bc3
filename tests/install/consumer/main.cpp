// One tick of the installed walking controller: the robot model from the installed URDF, a
// sensor frame of the robot standing at half-sitting (each sole carrying half the weight), and
// the joint command the controller answers with. Prints "tick 0 ok" and the leg commands; exit 0
// when the command is finite and close to the posture it was given.
#include <cmath>
#include <cstdio>
#include <exception>
#include <string>

#include "controller/walking_controller.h"
#include "robot/sensor_frame.h"
#include "robot/urdf_loader.h"

int main(int argc, char** argv) {
  try {
    const std::string urdf = argc > 1 ? argv[1] : BIPED_URDF;
    const biped::RobotModel model = biped::load_urdf_file(urdf);

    biped::controller::WalkPlanParams walk;
    walk.enabled = true;
    walk.steps = 2;
    biped::controller::WalkingController controller(model, biped::controller::ControllerParams{}, walk);

    biped::SensorFrame s;
    s.q_rad = biped::half_sitting_posture();
    const double half_weight_n = 0.5 * model.total_mass_kg() * 9.81;
    for (auto& ft : s.ankle_ft) ft.force_n = {0.0, 0.0, half_weight_n};
    s.imu.accel_m_s2 = {0.0, 0.0, 9.81};

    const biped::controller::ControllerOutput& out = controller.step(s);
    double max_diff_rad = 0.0;
    for (int j = 0; j < biped::kNumJoints; ++j) {
      const double q = out.command.q_des_rad[j];
      if (!std::isfinite(q)) {
        std::printf("joint %s: command not finite\n", biped::kJointNames[j]);
        return 1;
      }
      max_diff_rad = std::fmax(max_diff_rad, std::fabs(q - s.q_rad[j]));
    }
    std::printf("model %s: %zu links, %.1f kg\n", model.name.c_str(), model.links.size(),
                model.total_mass_kg());
    std::printf("footprints planned: %zu\n", controller.footprints().size());
    std::printf("q_des_rad (right leg):");
    for (int j = 0; j < biped::JointIndex::kLegJoints; ++j) std::printf(" %.6f", out.command.q_des_rad[j]);
    std::printf("\nmax |q_des - q| = %.3g rad\n", max_diff_rad);
    if (max_diff_rad > 0.1) {
      std::printf("command far from the half-sitting posture\n");
      return 1;
    }
    std::printf("tick %llu ok\n", static_cast<unsigned long long>(out.telemetry.tick));
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "biped_consumer: %s\n", e.what());
    return 2;
  }
}
