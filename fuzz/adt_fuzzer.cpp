// Feeds arbitrary bytes to the action data table reader (docs/adt.md): it must refuse what is
// broken with an AdtError, never crash, hang or read out of bounds; what it accepts must write
// back to text that reads back the same.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "lam/adt/adt_xml.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const lam::adt::ActionDataTable t = lam::adt::parse_adt(text, "fuzz.xml");
    const std::string written = lam::adt::to_xml(t);
    if (lam::adt::to_xml(lam::adt::parse_adt(written, "written.xml")) != written) std::abort();
  } catch (const lam::adt::AdtError&) {
  }
  return 0;
}
