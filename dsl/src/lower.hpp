#pragma once
// Lowering: turns the syntax trees of all loaded files into the core model, checking names,
// units and the ontology's constraints, and reporting each problem at its token.

#include <memory>
#include <vector>

#include "error_handler.hpp"
#include "lam/core/primitive.hpp"
#include "lam/dsl/program.hpp"
#include "parser.hpp"

namespace lam::dsl {

/// One parsed file. Its SourceFile must outlive the items (they point into its text).
struct ParsedFile {
  std::unique_ptr<SourceFile> source;
  std::unique_ptr<ErrorHandler> handler;
  std::vector<ParsedItem> items;
};

/// Lowers every file's items into `program`, in dependency order of kinds (classes, robots,
/// actions, scenes, tasks, goals) so that a name may be used before the item that defines it.
/// `robot`, when not empty, is the robot every task is checked against whatever its scene names
/// (`--robot`).
void lower(const std::vector<ParsedFile*>& files, const PrimitiveCatalog& primitives, Program& program,
           const std::string& robot = {});

}  // namespace lam::dsl
