#include "parser.hpp"

#include <fmt/format.h>

#include "config.hpp"
#include "grammar.hpp"

namespace lam::dsl {

std::vector<ParsedItem> parse_items(const SourceFile& file, ErrorHandler& handler) {
  std::vector<ParsedItem> items;
  Iterator it = file.begin();
  const Iterator end = file.end();
  const auto skip_space = [&] {
    while (x3::parse(it, end, skipper())) {
    }
  };
  skip_space();
  while (it != end && !handler.too_many()) {
    const Iterator start = it;
    const std::size_t errors_before = handler.errors();
    ParsedItem parsed;
    int depth = 0;
    handler.clear_starts();
    try {
      const bool ok = x3::phrase_parse(
          it, end, x3::with<error_handler_tag>(std::ref(handler))[x3::with<depth_tag>(std::ref(depth))[item()]],
          skipper(), parsed.node);
      if (!ok) {
        handler.expected(start, "'import', 'action', 'class', 'robot', 'scene', 'task' or 'goal'");
        it = handler.resync(start, start, /*top_level=*/true);
      }
    } catch (const grammar::NestingTooDeep& e) {
      handler.error(e.where, fmt::format("calls are nested more than {} deep", grammar::kMaxNesting));
      it = handler.resync(start, e.where, /*top_level=*/true);
    } catch (const x3::expectation_failure<Iterator>& e) {
      handler.expected(e.where(), e.which());
      it = handler.resync(start, e.where(), /*top_level=*/true);
    }
    if (it == start) ++it;  // always move on
    parsed.broken = handler.errors() != errors_before;
    items.push_back(std::move(parsed));
    skip_space();
    while (it != end && *it == ';') {
      ++it;
      skip_space();
    }
  }
  return items;
}

}  // namespace lam::dsl
