#pragma once
// The standard sensor flags (thesis 2.1.2.2): grasped and contact_z.

#include <memory>
#include <string>

#include "lam/core/plugin.hpp"
#include "lam/core/sensor.hpp"

namespace lam::sensors {

/// `grasped` or `contact_z`, or nullptr.
std::unique_ptr<Sensor> make(const std::string& name);
void register_all(PluginRegistrar& registrar);

}  // namespace lam::sensors
