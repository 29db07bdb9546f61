// The database folder's index (docs/compilation.md): used while a file is unchanged, refreshed
// when it changes, rebuilt when it is broken.

#include "lam/compile/adt_index.hpp"

#include <unistd.h>

#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "compile_fixtures.hpp"
#include "lam/adt/adt_xml.hpp"

namespace lam::compile {
namespace {

using testing::action;
using testing::executed;

adt::ActionDataTable writable(const std::string& main) {
  adt::ActionDataTable t = executed(action("put_on_top"), {{Role::main, main}, {Role::primary, "kitchen_table"}});
  t.instruction = "put_on_top(main = a, primary = table)";
  t.refframe = "world";
  t.robot = "lwr_sdh";
  t.recording_uri = "trace.csv";
  for (adt::ActionChunk& c : t.chunks) {
    c.context = "a chunk";
    c.grasp_ungrasp = "none";
  }
  return t;
}

std::string read(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class AdtIndex : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("lam_index_test_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    adt::write_adt(dir_ / "run1" / "adt" / "01_put_on_top.xml", writable("red_apple"));
    adt::write_adt(dir_ / "run2" / "adt" / "01_put_on_top.xml", writable("orange"));
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

TEST_F(AdtIndex, TheTextReadsBackAsWritten) {
  FolderIndex index;
  adt::ActionDataTable t = writable("red_apple");
  t.chunks[0].primitives[1].arguments = "target = main, name = \"tab\there\\nnewline\"";
  index["a/b.xml"] = {123, 456, t};
  const auto back = parse_index(index_text(index));
  ASSERT_TRUE(back);
  EXPECT_EQ(index_text(*back), index_text(index));
  EXPECT_EQ(back->at("a/b.xml").table.chunks[0].primitives[1].arguments, t.chunks[0].primitives[1].arguments);
  EXPECT_FALSE(parse_index("lam-adt-index 2\n"));
  EXPECT_FALSE(parse_index("lam-adt-index 1\nT\tx\tnot a number\t1\tput_on_top\tsuccess\t1\n"));
  EXPECT_FALSE(parse_index("lam-adt-index 1\nP\tarm_move\tdone\tx\n"));  // a primitive before any table
}

TEST_F(AdtIndex, AnUnchangedFileIsReadFromTheIndexAChangedOneAgain) {
  std::vector<std::string> errors;
  AdtDatabase first = read_database({dir_}, errors);
  ASSERT_TRUE(errors.empty());
  ASSERT_EQ(first.tables().size(), 2u);
  ASSERT_TRUE(std::filesystem::exists(dir_ / kIndexFile));
  // An index that says otherwise than the file, with the file's size and time, is believed.
  std::string text = read(dir_ / kIndexFile);
  const auto at = text.find("\tred_apple\n");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 10, "\tgreen_pea");
  std::ofstream(dir_ / kIndexFile) << text;
  AdtDatabase second = read_database({dir_}, errors);
  EXPECT_EQ(second.tables()[0].table.objects.at(Role::main).cls, "green_pea");
  // The file changed: read again, the index mended.
  adt::write_adt(dir_ / "run1" / "adt" / "01_put_on_top.xml", writable("green_apple_of_a_longer_name"));
  AdtDatabase third = read_database({dir_}, errors);
  EXPECT_EQ(third.tables()[0].table.objects.at(Role::main).cls, "green_apple_of_a_longer_name");
  EXPECT_NE(read(dir_ / kIndexFile).find("green_apple_of_a_longer_name"), std::string::npos);
  EXPECT_EQ(third.examples("arm_move", "main").size(), 4u);
}

TEST_F(AdtIndex, ABrokenIndexIsRebuiltAndARemovedFileDropped) {
  std::vector<std::string> errors;
  read_database({dir_}, errors);
  std::ofstream(dir_ / kIndexFile) << "lam-adt-index 1\nT\tgarbage\n";
  std::filesystem::remove_all(dir_ / "run2");
  AdtDatabase db = read_database({dir_}, errors);
  EXPECT_TRUE(errors.empty());
  ASSERT_EQ(db.tables().size(), 1u);
  EXPECT_EQ(db.tables()[0].table.objects.at(Role::main).cls, "red_apple");
  const auto index = parse_index(read(dir_ / kIndexFile));
  ASSERT_TRUE(index);
  EXPECT_EQ(index->size(), 1u);
}

}  // namespace
}  // namespace lam::compile
