// Instantiates the grammar once for the parser's iterator and context types.

#include "config.hpp"
#include "grammar_def.hpp"

namespace lam::dsl::grammar {
BOOST_SPIRIT_INSTANTIATE(item_type, iterator_type, context_type)
BOOST_SPIRIT_INSTANTIATE(skipper_type, iterator_type, x3::unused_type)
}  // namespace lam::dsl::grammar
