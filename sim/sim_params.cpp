#include "sim/sim_params.h"
// Validation lives in simulation.cpp next to its use; this unit keeps the header compiled alone.
