#include "controller/walking_params.h"

#include <gtest/gtest.h>

#include <string>

#include "base/input_error.h"

namespace biped::controller {
namespace {

template <class P>
std::string error_of(const P& p) {
  try {
    p.validate();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(WalkingParams, DefaultsAreValid) {
  EXPECT_EQ(error_of(ControllerParams{}), "");
  EXPECT_EQ(error_of(WalkPlanParams{}), "");
}

TEST(WalkingParams, BadValuesNameTheirKeyAndRange) {
  ControllerParams c;
  c.com_height_m = 1.5;
  EXPECT_NE(error_of(c).find("controller.com_height_m = 1.5"), std::string::npos) << error_of(c);
  c = ControllerParams{};
  c.stabilizer.damping_nms_rad = -3;
  EXPECT_NE(error_of(c).find("controller.stabilizer.damping_nms_rad"), std::string::npos);
  c = ControllerParams{};
  c.lookahead_steps = 0;
  EXPECT_NE(error_of(c).find("controller.lookahead_steps"), std::string::npos);
  c = ControllerParams{};
  c.reactive.off_plan_force_difference_damping_ns_m = 5.0;  // 0 (off) or at least 10
  EXPECT_NE(error_of(c).find("controller.reactive.off_plan_force_difference_damping_ns_m = 5"), std::string::npos)
      << error_of(c);
  c.reactive.off_plan_force_difference_damping_ns_m = 0.0;
  EXPECT_EQ(error_of(c), "");
  c.reactive.off_plan_ground_follow_cop_fraction = 1.5;  // a fraction of the sole
  EXPECT_NE(error_of(c).find("controller.reactive.off_plan_ground_follow_cop_fraction = 1.5"), std::string::npos)
      << error_of(c);
  c.reactive.off_plan_ground_follow_cop_fraction = 0.0;
  EXPECT_EQ(error_of(c), "");
  WalkPlanParams w;
  w.single_support_s = 0.0;
  EXPECT_NE(error_of(w).find("walk.single_support_s"), std::string::npos);
  w = WalkPlanParams{};
  w.step_lengths_m.clear();
  EXPECT_NE(error_of(w).find("walk.step_lengths_m"), std::string::npos);
}

}  // namespace
}  // namespace biped::controller
