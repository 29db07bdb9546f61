#pragma once
// The `.act` grammar's entry point (docs/dsl.md): one top-level item at a time, so the driver can
// resume after an error. The rules are defined in grammar_def.hpp and instantiated in grammar.cpp.

#include <boost/spirit/home/x3.hpp>

#include "ast.hpp"

namespace lam::dsl::grammar {

namespace x3 = boost::spirit::x3;

/// Calls nested deeper than this are refused before the parser's recursion can exhaust the stack.
inline constexpr int kMaxNesting = 32;

/// Thrown (past the rules' error handlers) when calls nest deeper than kMaxNesting.
struct NestingTooDeep {
  const char* where;
};

struct item_class;
using item_type = x3::rule<item_class, ast::Item>;
BOOST_SPIRIT_DECLARE(item_type)

struct skipper_class;
using skipper_type = x3::rule<skipper_class>;
BOOST_SPIRIT_DECLARE(skipper_type)

}  // namespace lam::dsl::grammar

namespace lam::dsl {
grammar::item_type const& item();
grammar::skipper_type const& skipper();
}  // namespace lam::dsl
