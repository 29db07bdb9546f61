// Reading recordings, and refusing the ones that cannot be learned from with the file and what
// is wrong (docs/learning.md).

#include "lam/learning/recording.hpp"

#include <filesystem>
#include <fstream>

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "lam/learning/demonstration.hpp"

namespace lam::learning {
namespace {

using ::testing::HasSubstr;

const char* kHeader = "t,action,column,primitive,ee_x,ee_y,ee_z,ee_qw,ee_qx,ee_qy,ee_qz,goal_x,goal_y,goal_z,"
                      "hand_q0,hand_q1,tactile_0,grasped,force_x,force_y,force_z,contact_z,"
                      "obj_cup_1_x,obj_cup_1_y,obj_cup_1_z,obj_cup_1_yaw,rel_cup_1__table,rel_hand__cup_1";

std::filesystem::path write(const std::string& name, const std::string& text) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() / ("lam_recording_test_" + name);
  std::ofstream(path) << text;
  return path;
}

std::string row(double t, const std::string& rel_table = "T", const std::string& rel_hand = "N",
                const std::string& z = "0.05") {
  return fmt::format("{},1,1,arm_move,0.5,0,0.3,1,0,0,0,,,,0.1,0.2,0,0,0,0,0,0,0.4,0.1,{},0.3,{},{}\n", t, z, rel_table,
                     rel_hand);
}

std::string error_of(const std::string& name, const std::string& text) {
  try {
    read_recording(write(name, text));
  } catch (const RecordingError& e) {
    return e.what();
  }
  return "";
}

TEST(Recording, ReadsTheSensorColumnsAndIgnoresTheEnginesOwn) {
  const Recording r = read_recording(write("good.csv", std::string(kHeader) + "\n" + row(0) + row(0.01, "T", "T")));
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r.hand_q[0].size(), 2);
  ASSERT_EQ(r.objects.size(), 1u);
  EXPECT_EQ(r.objects[0].name, "cup_1");  // an underscore in a name
  EXPECT_NEAR((*r.objects[0].pose[1])[3], 0.3, 1e-12);
  ASSERT_NE(r.relation("cup_1", "hand"), nullptr);
  EXPECT_EQ(r.relation("hand", "cup_1")->values[1], Rel::T);
}

TEST(Recording, ReadsTheObjectsTopsWhereTheyAreRecorded) {
  const std::string header = std::string(kHeader) + ",top_cup_1";
  const Recording r = read_recording(write("top.csv", header + "\n" + row(0).insert(row(0).size() - 1, ",0.09") +
                                                       row(0.01).insert(row(0.01).size() - 1, ",")));
  ASSERT_EQ(r.objects[0].top.size(), 2u);
  EXPECT_NEAR(*r.objects[0].top[0], 0.09, 1e-12);
  EXPECT_FALSE(r.objects[0].top[1]);  // not seen
  EXPECT_TRUE(read_recording(write("good.csv", std::string(kHeader) + "\n" + row(0) + row(0.01))).objects[0].top.empty());
  EXPECT_THAT(error_of("top_of_none.csv", std::string(kHeader) + ",top_jug" + "\n" + row(0).insert(row(0).size() - 1, ",0.1") +
                                              row(0.01).insert(row(0.01).size() - 1, ",0.1")),
              HasSubstr("top_of_none.csv: column 29 ('top_jug') names no object of the obj_<name>_* columns"));
}

TEST(Recording, OfTwoSamplesWithOneTimeTheFirstIsKept) {
  const Recording r = read_recording(write("twice.csv", std::string(kHeader) + "\n" + row(0) + row(0.01, "T", "T") + row(0.01) + row(0.02)));
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r.relations[1].values[1], Rel::T);
}

TEST(Recording, ARunDirectoryIsReadThroughItsTrace) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "lam_recording_test_run";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "trace.csv") << kHeader << "\n" << row(0) << row(0.01);
  EXPECT_EQ(read_recording(dir).size(), 2u);
}

TEST(Recording, BadRecordingsAreRefusedNamingTheFileAndWhat) {
  const std::string header(kHeader);
  EXPECT_THAT(error_of("one.csv", header + "\n" + row(0)), HasSubstr("one.csv: 1 sample; a recording needs at least two"));
  std::string no_ee = header;
  no_ee.replace(no_ee.find("ee_z"), 4, "ee_w");
  EXPECT_THAT(error_of("no_ee.csv", no_ee + "\n" + row(0) + row(0.01)), HasSubstr("no_ee.csv: the header has no 'ee_z' column"));
  EXPECT_THAT(error_of("nan.csv", header + "\n" + row(0) + row(0.01, "T", "N", "nan")),
              HasSubstr("nan.csv:3: column 'obj_cup_1_z' holds 'nan', not a finite number"));
  EXPECT_THAT(error_of("short.csv", header + "\n" + row(0) + "0.01,1\n"), HasSubstr("short.csv:3: 2 cells, the header has 28"));
  EXPECT_THAT(error_of("back.csv", header + "\n" + row(0.02) + row(0.01)), HasSubstr("back.csv:3: time 0.01 comes before 0.02"));
  EXPECT_THAT(error_of("rel.csv", header + "\n" + row(0) + row(0.01, "X")), HasSubstr("rel.csv:3: column 'rel_cup_1__table' holds 'X'"));
  const std::string no_rel = header.substr(0, header.find(",rel_"));
  const std::string cells = row(0).substr(0, row(0).find(",T,N")) + "\n";
  EXPECT_THAT(error_of("norel.csv", no_rel + "\n" + cells + cells), HasSubstr("norel.csv: the header has no rel_<a>__<b> column"));
  EXPECT_THAT(error_of("empty.csv", ""), HasSubstr("empty.csv: the file is empty"));
  EXPECT_THAT(error_of("missing.csv/nothing", ""), HasSubstr("cannot be read"));
}

TEST(Recording, ARecordingWhereNoRelationChangesShowsNoAction) {
  const Recording r = read_recording(write("still.csv", std::string(kHeader) + "\n" + row(0) + row(0.01) + row(0.02)));
  try {
    analyse(r);
    FAIL() << "analysed";
  } catch (const RecordingError& e) {
    EXPECT_THAT(e.what(), HasSubstr("still.csv: no touching relation changes"));
  }
}

TEST(Recording, AFlickerShorterThanTheDebounceIsNoChange) {
  std::vector<double> t;
  for (int i = 0; i < 10; ++i) t.push_back(i * 0.02);
  using R = std::vector<Rel>;
  const R flicker = {Rel::N, Rel::N, Rel::T, Rel::T, Rel::N, Rel::N, Rel::N, Rel::T, Rel::T, Rel::T};
  EXPECT_EQ(debounce(t, flicker, 0.1), (R{Rel::N, Rel::N, Rel::N, Rel::N, Rel::N, Rel::N, Rel::N, Rel::T, Rel::T, Rel::T}));
}

}  // namespace
}  // namespace lam::learning
