// The solver's logging after quiet_solver_log(): no "Logging before InitGoogleLogging()" notice,
// no warnings, errors still shown.
#include <gtest/gtest.h>
#include <glog/logging.h>

#include <string>

#include "calib/solver_log.h"

namespace biped::calib {
namespace {

TEST(QuietSolverLog, WarningsAreDroppedErrorsKept) {
  quiet_solver_log();
  quiet_solver_log();  // a second call changes nothing
  ::testing::internal::CaptureStderr();
  LOG(WARNING) << "a rank-deficiency warning";
  LOG(ERROR) << "a solver error";
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(err.find("rank-deficiency"), std::string::npos) << err;
  EXPECT_EQ(err.find("InitGoogleLogging"), std::string::npos) << err;
  EXPECT_NE(err.find("a solver error"), std::string::npos) << err;
}

}  // namespace
}  // namespace biped::calib
