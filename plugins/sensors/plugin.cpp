// The standard sensors as a plugin library (liblam_sensors.so).
#include "standard_sensors.hpp"

LAM_PLUGIN(registrar) { lam::sensors::register_all(registrar); }
