// A plugin whose primitive cannot be made (say, its hardware is missing).
#include <stdexcept>

#include "test_components.hpp"

LAM_PLUGIN(registrar) {
  registrar.add_primitive({"test_broken", "needs hardware that is not there", {}},
                          []() -> std::unique_ptr<lam::Component> { throw std::runtime_error("no hardware found"); });
}
