#pragma once
// Shared by the compilation tests: the standard library loaded once, and ADTs made from its
// actions as if each had run with the parameters it writes.

#include <map>
#include <string>

#include "lam/adt/action_data_table.hpp"
#include "lam/compile/compiled_action.hpp"
#include "lam/dsl/load.hpp"

namespace lam::compile::testing {

inline const dsl::Program& library() {
  static const dsl::LoadResult loaded = [] {
    dsl::LoadOptions options;
    options.with_std = true;
    return dsl::load_files({}, options);
  }();
  return loaded.program;
}

inline const ActionDef& action(const std::string& id) { return *library().ontology.find(id); }

/// An ADT of `a` succeeding with objects of these classes, each primitive having run as written.
inline adt::ActionDataTable executed(const ActionDef& a, const std::map<Role, std::string>& classes) {
  adt::ActionDataTable t;
  t.name = a.id;
  t.outcome = "success";
  t.sec_match = true;
  t.sec = sec_lines(a);
  for (const auto& [role, cls] : classes)
    if (!cls.empty()) t.objects[role] = {cls + "1", cls, {}};
  for (std::size_t s = 0; s < a.steps.size(); ++s) {
    adt::ActionChunk chunk;
    chunk.column = static_cast<int>(s) + 1;
    for (const PrimitiveCall& call : a.steps[s]) {
      adt::AdtPrimitive p;
      p.name = call.name;
      const std::string text = call_text(call);
      p.arguments = text.substr(call.name.size() + 1, text.size() - call.name.size() - 2);
      p.ended = "done";
      chunk.primitives.push_back(p);
    }
    t.chunks.push_back(chunk);
  }
  return t;
}

}  // namespace lam::compile::testing
