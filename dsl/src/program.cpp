#include "lam/dsl/program.hpp"

namespace lam::dsl {

const Task* Program::find_task(std::string_view name) const {
  for (const Task& t : tasks) {
    if (t.name == name) return &t;
  }
  return nullptr;
}

}  // namespace lam::dsl

namespace lam::dsl {

const Campaign* Program::find_campaign(std::string_view name) const {
  for (const Campaign& c : campaigns) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

}  // namespace lam::dsl
