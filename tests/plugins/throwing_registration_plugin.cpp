// A plugin whose registration itself fails.
#include <stdexcept>

#include "lam/core/plugin.hpp"

LAM_PLUGIN(registrar) {
  (void)registrar;
  throw std::runtime_error("configuration file missing");
}
