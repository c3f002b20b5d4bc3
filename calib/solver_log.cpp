#include "calib/solver_log.h"

#include <glog/logging.h>

#include <mutex>

namespace biped::calib {

void quiet_solver_log() {
  static std::once_flag once;
  std::call_once(once, [] {
    FLAGS_logtostderr = true;
    FLAGS_minloglevel = google::GLOG_ERROR;
    if (!google::IsGoogleLoggingInitialized()) google::InitGoogleLogging("biped");
  });
}

}  // namespace biped::calib
