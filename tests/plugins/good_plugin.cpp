// A well-formed plugin: one primitive with its signature and one sensor.
#include "test_components.hpp"

namespace {
class Wave : public lam::test::Greeter {
 public:
  std::string greet() const override { return "wave from a plugin"; }
};
}  // namespace

LAM_PLUGIN(registrar) {
  lam::PrimitiveSignature wave{"test_wave", "waves the hand", {}};
  lam::ParamSpec amplitude = lam::make_param("amplitude", lam::ParamKind::quantity, lam::Dimension::length, "how far");
  amplitude.default_value = lam::Value{lam::Quantity{0.01, lam::Dimension::length}};
  wave.params.push_back(amplitude);
  registrar.add_primitive(wave, [] { return std::make_unique<Wave>(); });
  registrar.add(lam::ComponentKind::sensor, "test_sensor", "always waves", [] { return std::make_unique<Wave>(); });
}
