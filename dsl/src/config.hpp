#pragma once
// The iterator and context types the grammar is instantiated for.

#include <functional>

#include <boost/spirit/home/x3.hpp>

#include "error_handler.hpp"
#include "grammar.hpp"

namespace lam::dsl {

using iterator_type = Iterator;
using phrase_context_type = x3::phrase_parse_context<grammar::skipper_type>::type;
/// with<error_handler_tag>[with<depth_tag>[item()]] under the skipper.
using context_type =
    x3::context<depth_tag, std::reference_wrapper<int>,
                x3::context<error_handler_tag, std::reference_wrapper<ErrorHandler>, phrase_context_type>>;

}  // namespace lam::dsl
