#pragma once
// The parse driver: parses a file one top-level item at a time, reporting syntax errors and
// resuming after each, so that every independent error in a file is found.

#include <vector>

#include "ast.hpp"
#include "error_handler.hpp"

namespace lam::dsl {

struct ParsedItem {
  ast::Item node;
  bool broken = false;  ///< a syntax error inside: not lowered (its parts may be missing)
};

std::vector<ParsedItem> parse_items(const SourceFile& file, ErrorHandler& handler);

}  // namespace lam::dsl
