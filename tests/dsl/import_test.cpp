// Imports (docs/dsl.md): relative to the importing file, then along the library path; cycles are
// errors; a file imported twice is loaded once; errors name the file they are in.

#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "lam/dsl/load.hpp"

namespace lam::dsl {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

class Imports : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("lam_import_test_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "lib");
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  static std::string text(const LoadResult& r) {
    std::string out;
    for (const Diagnostic& d : r.diagnostics) out += format(d);
    return out;
  }
  fs::path dir_;
};

TEST_F(Imports, ResolveBesideTheFileThenAlongTheLibraryPath) {
  write("lib/fruit.act", "class fruit { mass = 100 g }\n");
  write("local.act", "import \"lib/fruit.act\"\nclass apple : fruit { mass = 180 g }\n");
  const fs::path main = write("main.act", "import \"local.act\"\nimport \"plum.act\"\n");
  write("lib/plum.act", "import \"fruit.act\"\nclass plum : fruit {}\n");
  LoadOptions options;
  options.act_path = {dir_ / "lib"};
  const LoadResult r = load_files({main}, options);
  EXPECT_TRUE(r.ok()) << text(r);
  EXPECT_TRUE(r.program.classes.is_a("plum", "fruit"));
  EXPECT_EQ(r.program.files.size(), 4u);  // fruit.act once, though imported twice
}

TEST_F(Imports, ACycleIsAnErrorAtTheImportThatClosesIt) {
  write("a.act", "import \"b.act\"\nclass a {}\n");
  write("b.act", "class b {}\nimport \"a.act\"\n");
  const LoadResult r = load_files({dir_ / "a.act"});
  ASSERT_EQ(error_count(r.diagnostics), 1u) << text(r);
  EXPECT_EQ(r.diagnostics[0].file, (dir_ / "b.act").string());
  EXPECT_EQ(r.diagnostics[0].line, 2);
  EXPECT_THAT(r.diagnostics[0].message, HasSubstr("import cycle: a.act imports b.act imports a.act"));
}

TEST_F(Imports, AMissingImportSaysWhereItLooked) {
  const LoadResult r = load_files({write("a.act", "\n  import \"nowhere.act\"\n")});
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics[0].line, 2);
  EXPECT_EQ(r.diagnostics[0].column, 3);
  EXPECT_THAT(r.diagnostics[0].message, HasSubstr("cannot find 'nowhere.act' (looked beside"));
}

TEST_F(Imports, ErrorsInAnImportedFileNameThatFile) {
  write("bad.act", "class x { weight = 1 kg }\n");
  const LoadResult r = load_files({write("a.act", "import \"bad.act\"\n")});
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics[0].file, (dir_ / "bad.act").string());
  EXPECT_THAT(format(r.diagnostics[0]), HasSubstr("bad.act:1:11: error: unknown property 'weight'"));
}

TEST_F(Imports, AMissingFileIsReportedAsAWholeFileError) {
  const LoadResult r = load_files({dir_ / "absent.act", dir_});
  ASSERT_EQ(r.diagnostics.size(), 2u);
  EXPECT_EQ(format(r.diagnostics[0]), (dir_ / "absent.act").string() + ": error: cannot open the file\n");
  EXPECT_THAT(r.diagnostics[1].message, HasSubstr("is a folder"));
}

TEST_F(Imports, TheStandardLibraryIsFoundOnTheDefaultPath) {
  const LoadResult r = load_files({write("a.act", "import \"std.act\"\n")});
  EXPECT_TRUE(r.ok()) << text(r);
  EXPECT_EQ(r.program.ontology.actions().size(), 31u);
}

}  // namespace
}  // namespace lam::dsl
