// The shared range check: a value outside what is allowed is an InputError naming key and value.
#include "base/range_check.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "base/input_error.h"

namespace biped {
namespace {

std::string message_of(double v) {
  try {
    check_range("controller.stabilizer.damping_nms_rad", v, 1.0, 1e5);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(RangeCheck, AValueInsideTheRangeOrOnItsBoundsPasses) {
  EXPECT_EQ(message_of(1.0), "");
  EXPECT_EQ(message_of(500.0), "");
  EXPECT_EQ(message_of(1e5), "");
}

TEST(RangeCheck, AValueOutsideNamesTheKeyTheValueAndTheRange) {
  EXPECT_EQ(message_of(0.5), "controller.stabilizer.damping_nms_rad = 0.5: expected a number in [1, 100000]");
  EXPECT_NE(message_of(2e5), "");
}

TEST(RangeCheck, NotANumberAndInfinityAreRefused) {
  EXPECT_NE(message_of(std::nan("")), "");
  EXPECT_NE(message_of(std::numeric_limits<double>::infinity()), "");
}

TEST(RangeCheck, CheckInputSaysWhatWasExpected) {
  EXPECT_NO_THROW(check_input(true, "walk.steps", -1, "an integer in [0, 1000]"));
  try {
    check_input(false, "walk.steps", -1, "an integer in [0, 1000]");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "walk.steps = -1: expected an integer in [0, 1000]");
  }
}

}  // namespace
}  // namespace biped
