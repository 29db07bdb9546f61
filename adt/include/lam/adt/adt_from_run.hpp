#pragma once
// The action data table of an action a run executed (thesis 3.3.1: "We create one ADT for each
// executed action"), from what the engine recorded of it.

#include <string>

#include "lam/adt/action_data_table.hpp"
#include "lam/core/scene.hpp"
#include "lam/core/task_runner.hpp"

namespace lam::adt {

/// `scene` gives the objects' classes; `recording_uri` is where the run's trace is, relative to
/// the ADT. Chunks are those of the pass that ended the action (a recovery starts a column again).
ActionDataTable adt_of(const ActionResult& action, const Scene& scene, const std::string& robot,
                       const std::string& recording_uri);

/// "put_on_top(main = cube1, primary = table, secondary = box1)": the invocation, with the roles
/// the task gave (not the supports the engine inferred).
std::string instruction_of(const ActionResult& action);

}  // namespace lam::adt
