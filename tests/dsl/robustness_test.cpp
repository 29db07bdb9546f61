// Whatever the input, the loader reports and returns: no crash, no hang, no stack overflow.

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "lam/dsl/load.hpp"

namespace lam::dsl {
namespace {

using ::testing::HasSubstr;

LoadResult load(std::string_view text) {
  LoadOptions options;
  options.act_path.clear();
  options.follow_imports = false;
  return load_source(text, "noise.act", options);
}

TEST(Robustness, DeeplyNestedCallsAreRefusedNotRecursedInto) {
  std::string text = "class c { shape = ";
  for (int i = 0; i < 100000; ++i) text += "f(";
  const LoadResult r = load(text);
  ASSERT_FALSE(r.ok());
  EXPECT_THAT(r.diagnostics[0].message, HasSubstr("nested more than 32 deep"));
}

TEST(Robustness, MegabytesOfNoiseAreOneErrorNotATextFile) {
  std::mt19937 rng(42);
  std::uniform_int_distribution<int> byte(0, 255);
  std::string text(2 << 20, '\0');
  for (char& c : text) c = static_cast<char>(byte(rng));
  const LoadResult r = load(text);
  EXPECT_FALSE(r.ok());
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_THAT(r.diagnostics[0].message, HasSubstr("not a text file"));
}

TEST(Robustness, NulBytesAndInvalidUtf8SayWhereTheFileStopsBeingText) {
  const LoadResult nul = load(std::string("class a {}\n\0\0class b {}", 23));
  ASSERT_EQ(nul.diagnostics.size(), 1u);
  EXPECT_EQ(nul.diagnostics[0].message, "not a text file (a NUL byte at line 2, byte 1 of the line)");

  const LoadResult utf = load("class \xff\xfe {}\n");
  ASSERT_EQ(utf.diagnostics.size(), 1u);
  EXPECT_EQ(utf.diagnostics[0].message, "not a text file (bytes that are not UTF-8 at line 1, byte 7 of the line)");

  const LoadResult cut = load("# caf\xc3");  // a sequence cut short by the end of the file
  EXPECT_THAT(cut.diagnostics.at(0).message, HasSubstr("not UTF-8 at line 1"));
  EXPECT_TRUE(load("# caf\xc3\xa9, \xe2\x86\x92 and \xf0\x9f\x8d\x8e are text\n").ok());
}

TEST(Robustness, LongInputsWithoutNewlinesAndUnclosedBlocks) {
  EXPECT_FALSE(load(std::string(1 << 20, '{')).ok());
  EXPECT_FALSE(load("action a { sec { " + std::string(100000, 'N') + " ").ok());
  EXPECT_FALSE(load(std::string(200000, '(')).ok());
  EXPECT_FALSE(load("\"" + std::string(100000, 'x')).ok());
  EXPECT_TRUE(load("").ok());
  EXPECT_TRUE(load("   \n# only a comment\n// and another").ok());
}

TEST(Robustness, NumbersOutOfRangeAreErrors) {
  const LoadResult r = load("class a { mass = 1e400 kg; friction = -1e-400 }\n");
  ASSERT_EQ(error_count(r.diagnostics), 1u);
  EXPECT_THAT(r.diagnostics[0].message, HasSubstr("too large"));
}

/// Inputs the fuzzer once found troublesome stay here as regression tests.
TEST(Robustness, FuzzerRegressionsLoadWithoutCrashing) {
  namespace fs = std::filesystem;
  std::size_t count = 0;
  for (const auto& entry : fs::directory_iterator("tests/dsl/regressions")) {
    std::ifstream in(entry.path(), std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    (void)load(s.str());
    ++count;
  }
  EXPECT_GT(count, 0u);
}

}  // namespace
}  // namespace lam::dsl
