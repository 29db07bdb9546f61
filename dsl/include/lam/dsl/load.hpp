#pragma once
// Loading `.act` files: parse, follow imports, lower to the core model, validate, and report
// every problem found in the contract format.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "lam/core/primitive.hpp"
#include "lam/dsl/diagnostic.hpp"
#include "lam/dsl/program.hpp"

namespace lam::dsl {

struct LoadOptions {
  /// Folders searched for imports not found beside the importing file (docs/dsl.md).
  std::vector<std::filesystem::path> act_path = default_act_path();
  /// The primitives calls are checked against.
  PrimitiveCatalog primitives = PrimitiveCatalog::standard();
  /// Also load `std.act` (the whole library) before the given files.
  bool with_std = false;
  /// The robot every task is checked against (its grasp types), whatever its scene names
  /// (`--robot`); empty: the scene's. When the files do not declare it, NAME.act along the
  /// library path is loaded too (a robot dropped into a robots/ folder).
  std::string robot;
  /// Follow `import` statements (off for fuzzing: an import then is an error).
  bool follow_imports = true;

  /// `LAM_ACT_PATH` (colon-separated), then the source tree's actions/ and robots/, then the
  /// install prefix's share folder.
  static std::vector<std::filesystem::path> default_act_path();
};

struct LoadResult {
  Program program;
  std::vector<Diagnostic> diagnostics;

  bool ok() const { return error_count(diagnostics) == 0; }
};

/// Loads files (and what they import). Errors are collected, never thrown.
LoadResult load_files(const std::vector<std::filesystem::path>& files, const LoadOptions& options = {});

/// Loads `.act` text as if it were the file `path` (imports resolve relative to its folder).
LoadResult load_source(std::string_view text, const std::string& path, const LoadOptions& options = {});

}  // namespace lam::dsl
