#include "lam/demonstrator/operator_model.hpp"

namespace lam::demonstrator {

OperatorModel OperatorModel::kinesthetic() {
  OperatorModel m;
  m.name = "kinesthetic";
  return m;  // the defaults are a person guiding a compliant arm
}

OperatorModel OperatorModel::vr() {
  OperatorModel m;
  m.name = "vr";
  m.reach_speed = 0.3;
  m.reach_time_base = 0.4;
  m.turn_speed = 1.5;
  m.via_probability = 0.8;
  m.via_aside = 0.25;
  m.via_max = 0.08;
  m.miss = 0.15;
  m.miss_max = 0.04;
  m.reaction_max = 0.5;
  m.hesitation_probability = 0.3;
  m.hesitation_max = 0.8;
  m.tremor = 0.004;  // a hand in the air, nothing to damp it
  m.wander_probability = 0.4;
  m.wander = 0.025;
  m.preshape_change_probability = 0.3;
  m.finger_speed_min = 0.5;
  return m;
}

std::optional<OperatorModel> operator_model(std::string_view name) {
  if (name == "kinesthetic") return OperatorModel::kinesthetic();
  if (name == "vr") return OperatorModel::vr();
  return std::nullopt;
}

}  // namespace lam::demonstrator
