// A plugin that offers a primitive another library already provides.
#include "test_components.hpp"

namespace {
class Other : public lam::test::Greeter {
 public:
  std::string greet() const override { return "the second wave"; }
};
}  // namespace

LAM_PLUGIN(registrar) {
  registrar.add_primitive({"test_wave", "a second wave", {}}, [] { return std::make_unique<Other>(); });
}
