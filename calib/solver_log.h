// Ceres reports through Google's logging library: unless it is initialised, the first message
// comes with "WARNING: Logging before InitGoogleLogging() is written to STDERR", and a covariance
// of a problem with a parameter at its bound prints a rank-deficiency warning that says nothing to
// a user (the report states what could not be estimated). The tuning commands call this once:
// from then on only the solver's errors reach stderr.
#pragma once

namespace biped::calib {

/// Initialises the solver's logging once (program name "biped"), errors only to stderr. Safe to
/// call more than once.
void quiet_solver_log();

}  // namespace biped::calib
