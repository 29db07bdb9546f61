#pragma once
// The abstract sensor flags of thesis 2.1.2.2 as components: each reads the drivers and says
// whether its flag is raised. lam's standard sensors (plugins/sensors) are `grasped` (the mean
// tactile force of every finger over the robot's grasp_threshold) and `contact_z` (the external
// force on the end effector along z over its contact_threshold).

#include <string>

#include "lam/core/drivers.hpp"
#include "lam/core/robot.hpp"

namespace lam {

class BOOST_SYMBOL_VISIBLE Sensor : public Component {
 public:
  /// Takes the thresholds the flag needs from the robot's declaration.
  virtual void configure(const RobotDecl& robot) = 0;
  virtual bool read(const ArmDriver& arm, const HandDriver& hand) const = 0;
};

}  // namespace lam
