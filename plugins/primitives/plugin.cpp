// The standard primitives as a plugin library (liblam_primitives.so).
#include "standard_primitives.hpp"

LAM_PLUGIN(registrar) { lam::primitives::register_all(registrar); }
