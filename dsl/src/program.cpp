#include "lam/dsl/program.hpp"

namespace lam::dsl {

const Task* Program::find_task(std::string_view name) const {
  for (const Task& t : tasks) {
    if (t.name == name) return &t;
  }
  return nullptr;
}

}  // namespace lam::dsl
