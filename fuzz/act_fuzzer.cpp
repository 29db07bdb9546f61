// Feeds arbitrary bytes to the .act loader: it must report errors, never crash, hang or overflow
// the stack. Crashers found are kept in tests/dsl/regressions/ and replayed by the unit tests.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "lam/dsl/load.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const lam::dsl::LoadOptions options = [] {
    lam::dsl::LoadOptions o;
    o.act_path.clear();
    o.follow_imports = false;
    return o;
  }();
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const lam::dsl::LoadResult result = lam::dsl::load_source(text, "fuzz.act", options);
  for (const lam::dsl::Diagnostic& d : result.diagnostics) (void)lam::dsl::format(d);
  return 0;
}
