// Golden diagnostics: every tests/dsl/golden/NAME.act is checked and its diagnostics, in the
// contract format, must equal NAME.expected. LAM_UPDATE_GOLDEN=1 rewrites the .expected files.

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "lam/dsl/load.hpp"

namespace lam::dsl {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<fs::path> golden_files() {
  std::vector<fs::path> out;
  for (const auto& entry : fs::directory_iterator("tests/dsl/golden")) {
    if (entry.path().extension() == ".act") out.push_back(entry.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

class Golden : public ::testing::TestWithParam<fs::path> {};

TEST_P(Golden, DiagnosticsMatchTheExpectedFile) {
  const fs::path act = GetParam();
  LoadOptions options;
  options.act_path = {"actions", "robots"};
  const LoadResult result = load_files({act}, options);
  std::string got;
  for (const Diagnostic& d : result.diagnostics) got += format(d);
  fs::path expected = act;
  expected.replace_extension(".expected");
  if (std::getenv("LAM_UPDATE_GOLDEN")) {
    std::ofstream(expected, std::ios::binary) << got;
    GTEST_SKIP() << "rewrote " << expected;
  }
  ASSERT_TRUE(fs::exists(expected)) << expected << " is missing; run with LAM_UPDATE_GOLDEN=1";
  EXPECT_EQ(got, read(expected));
  EXPECT_FALSE(result.ok()) << "a golden file exists to show errors";
}

INSTANTIATE_TEST_SUITE_P(Files, Golden, ::testing::ValuesIn(golden_files()),
                         [](const auto& info) { return info.param.stem().string(); });

}  // namespace
}  // namespace lam::dsl
