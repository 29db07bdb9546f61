// Feeds arbitrary bytes to the learner as a recording (docs/learning.md): reading, analysing,
// combining and writing must report errors, never crash, hang or read out of bounds.

#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "lam/learning/action_writer.hpp"
#include "lam/learning/combination.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    const lam::learning::Recording r = lam::learning::read_recording(in, "fuzz.csv");
    const std::vector<lam::learning::Demonstration> demos = {lam::learning::analyse(r)};
    (void)lam::learning::write_action("fuzzed", lam::learning::combine(demos), demos);
  } catch (const lam::learning::RecordingError&) {
  }
  return 0;
}
