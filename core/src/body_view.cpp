#include "lam/core/body_view.hpp"

namespace lam {

const char* part_name(ViewBody::Part part) {
  switch (part) {
    case ViewBody::Part::arm: return "arm";
    case ViewBody::Part::hand: return "hand";
    case ViewBody::Part::object: return "object";
    case ViewBody::Part::drop: return "drop";
    case ViewBody::Part::table: return "table";
  }
  return "object";
}

}  // namespace lam
