// Action data tables written and read back (thesis Figure 3.20; docs/adt.md), and reading that
// refuses what is broken, naming the file, the line and the element.

#include "lam/adt/adt_xml.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

namespace lam::adt {
namespace {

using ::testing::HasSubstr;

motion::Pose pose(double x, double y, double z, double yaw) {
  motion::Pose p;
  p.position = {x, y, z};
  p.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  return p;
}

ActionDataTable put_on_top() {
  ActionDataTable t;
  t.instruction = "put_on_top(main = cube1, primary = table, secondary = box1)";
  t.name = "put_on_top";
  t.refframe = "world";
  t.robot = "lwr_sdh";
  t.outcome = "success";
  t.sec_match = true;
  t.objects[Role::main] = {"cube1", "cube", {{0.5, 0.0, 0.025}, 0.3}};
  t.objects[Role::secondary] = {"box1", "box", {{0.55, 0.25, 0.04}, 0.0}};
  t.recording_uri = "../trace.csv";
  t.sec = {{"manipulator", "main", {"N", "T", "T", "N"}}, {"main", "secondary", {"N", "N", "T", "T"}},
           {"manipulator", "secondary", {"*", "*", "*", "*"}}};
  for (int c = 1; c <= 3; ++c) {
    ActionChunk chunk;
    chunk.column = c;
    chunk.context = "manipulator, main: N → T";
    chunk.start_time = c;
    chunk.end_time = c + 0.5;
    chunk.wrist_start = pose(0.4, 0.0, 0.45, 0.0);
    chunk.wrist_end = pose(0.5, 0.0, 0.05, 0.3);
    chunk.objects[Role::main] = {ObjectPlace{{0.5, 0.0, 0.025}, 0.3}, std::nullopt};
    chunk.objects[Role::secondary] = {ObjectPlace{{0.55, 0.25, 0.04}, 0.0}, ObjectPlace{{0.55, 0.25, 0.04}, 0.0}};
    chunk.grasp_ungrasp = c == 1 ? "grasp" : c == 3 ? "ungrasp" : "none";
    AdtPrimitive move;
    move.name = "arm_move";
    move.arguments = "target = main, offset = (0, 0, 0.1 m)";
    move.start_time = c;
    move.end_time = c + 0.4;
    move.ended = "done";
    move.goal = pose(0.5, 0.0, 0.125, 0.3);
    move.offset = TargetOffset{"main", "cube1", pose(0.0, 0.0, 0.1, 0.0)};
    AdtPrimitive grasp;
    grasp.name = "hand_grasp";
    grasp.start_time = c + 0.4;
    grasp.end_time = c + 0.5;
    grasp.ended = "stopped";
    chunk.primitives = {move, grasp};
    t.chunks.push_back(chunk);
  }
  return t;
}

void expect_near(const motion::Pose& a, const motion::Pose& b) {
  EXPECT_LT((a.position - b.position).norm(), 1e-4);
  EXPECT_LT(a.orientation.angularDistance(b.orientation), 1e-4);
}

TEST(AdtXml, WhatIsWrittenIsReadBack) {
  const ActionDataTable t = put_on_top();
  const ActionDataTable back = parse_adt(to_xml(t), "t.xml");
  EXPECT_EQ(back.instruction, t.instruction);
  EXPECT_EQ(back.name, "put_on_top");
  EXPECT_EQ(back.robot, "lwr_sdh");
  EXPECT_EQ(back.outcome, "success");
  EXPECT_TRUE(back.sec_match);
  ASSERT_EQ(back.objects.size(), 2u);
  EXPECT_EQ(back.objects.at(Role::main).cls, "cube");
  EXPECT_NEAR(back.objects.at(Role::main).pose.yaw, 0.3, 1e-4);
  EXPECT_FALSE(back.objects.count(Role::tool));  // void
  ASSERT_EQ(back.sec.size(), 3u);
  EXPECT_EQ(back.sec[1].first, "main");
  EXPECT_EQ(back.sec[1].entries, (std::vector<std::string>{"N", "N", "T", "T"}));
  EXPECT_EQ(back.sec[2].entries[0], "*");
  ASSERT_EQ(back.chunks.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    const ActionChunk &a = back.chunks[i], &b = t.chunks[i];
    EXPECT_EQ(a.column, b.column);
    EXPECT_EQ(a.context, b.context);
    EXPECT_NEAR(a.end_time, b.end_time, 1e-9);
    expect_near(a.wrist_end, b.wrist_end);
    EXPECT_EQ(a.grasp_ungrasp, b.grasp_ungrasp);
    ASSERT_TRUE(a.objects.at(Role::main).start);
    EXPECT_FALSE(a.objects.at(Role::main).end);  // void: not seen
    ASSERT_EQ(a.primitives.size(), 2u);
    EXPECT_EQ(a.primitives[0].arguments, "target = main, offset = (0, 0, 0.1 m)");
    ASSERT_TRUE(a.primitives[0].goal && a.primitives[0].offset);
    expect_near(*a.primitives[0].goal, *b.primitives[0].goal);
    EXPECT_EQ(a.primitives[0].offset->object, "cube1");
    expect_near(a.primitives[0].offset->pose, b.primitives[0].offset->pose);
    EXPECT_EQ(a.primitives[1].ended, "stopped");
    EXPECT_FALSE(a.primitives[1].goal);
  }
  // The same text again: nothing lost or added.
  EXPECT_EQ(to_xml(back), to_xml(t));
}

TEST(AdtXml, AFileIsWrittenAndRead) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() / "lam_adt_test" / "01_put_on_top.xml";
  write_adt(path, put_on_top());
  EXPECT_EQ(read_adt(path).chunks.size(), 3u);
  std::filesystem::remove_all(path.parent_path());
  EXPECT_THROW(read_adt(path), AdtError);
}

/// The error reading `xml` after `edit` replaced `from` by `to` in a sound ADT.
std::string error_after(const std::string& from, const std::string& to) {
  std::string xml = to_xml(put_on_top());
  const std::size_t at = xml.find(from);
  if (at == std::string::npos) return "the test's text is not in the ADT: " + from;
  xml.replace(at, from.size(), to);
  try {
    parse_adt(xml, "broken.xml");
  } catch (const AdtError& e) {
    return e.what();
  }
  return "no error";
}

TEST(AdtXml, BrokenTablesAreRefusedNamingFileLineAndElement) {
  // Each: what is broken, and what the message must say.
  EXPECT_THAT(error_after("<robot>", "<robt>"), HasSubstr("not well-formed"));
  EXPECT_THAT(error_after("<robot>lwr_sdh</robot>", "<robot>lwr_sdh</robot><colour>red</colour>"),
              HasSubstr("broken.xml:6: <colour>: unknown element in <action>"));
  EXPECT_THAT(error_after("<name>put_on_top</name>", ""), HasSubstr("<action>: has no <name>"));
  EXPECT_THAT(error_after(">success<", ">maybe<"), HasSubstr("<outcome>: 'maybe' is neither success nor failure"));
  EXPECT_THAT(error_after(" sec_match=\"true\"", ""), HasSubstr("<outcome>: needs sec_match"));
  EXPECT_THAT(error_after("<pose>0.5000 0.0000 0.0250 0.3000</pose>", "<pose>0.5 0 0.025</pose>"),
              HasSubstr("<pose>: holds 3 numbers, not 4"));
  EXPECT_THAT(error_after("<pose>0.5000 0.0000 0.0250 0.3000</pose>", "<pose>0.5 zero 0.025 0</pose>"),
              HasSubstr("'zero' is not a number"));
  EXPECT_THAT(error_after("first=\"main\"", "first=\"mane\""), HasSubstr("<sec_line>: needs first=\"…\", a role name"));
  EXPECT_THAT(error_after("<sec_entry>T</sec_entry>", "<sec_entry>Y</sec_entry>"), HasSubstr("'Y' is none of N, T, A, *"));
  EXPECT_THAT(error_after("<sec_entry>N</sec_entry>", ""), HasSubstr("<sec_line>: has 4 entries, the first line 3"));
  EXPECT_THAT(error_after("column=\"2\"", "column=\"7\""), HasSubstr("needs column=\"…\", a column from 1 to 3"));
  EXPECT_THAT(error_after("column=\"2\"", "column=\"1\""), HasSubstr("column 1 comes after column 1"));
  EXPECT_THAT(error_after("<grasp_ungrasp>none</grasp_ungrasp>", "<grasp_ungrasp>squeeze</grasp_ungrasp>"),
              HasSubstr("'squeeze' is none of grasp, ungrasp, none"));
  EXPECT_THAT(error_after("<ended>done</ended>", "<ended>maybe</ended>"), HasSubstr("'maybe' is none of done"));
  EXPECT_THAT(error_after("<end_time>1.400</end_time>", "<end_time>0.500</end_time>"), HasSubstr("ends before it starts"));
  EXPECT_THAT(error_after("<start_time>1.000</start_time>", "<start_time>-1</start_time>"),
              HasSubstr("a time cannot be negative"));
  EXPECT_THAT(error_after("role=\"main\"", "role=\"handle\""), HasSubstr("<offset>: needs role"));
  EXPECT_THAT(error_after("<start>0.4000 0.0000 0.4500 1.00000 0.00000 0.00000 0.00000</start>", "<start>0 0 0 2 0 0 0</start>"),
              HasSubstr("the quaternion's norm is 2, not 1"));
  EXPECT_THAT(error_after("<wrist>", "<wrist><start>0 0 0 1 0 0 0</start>"), HasSubstr("<start>: appears twice in <wrist>"));
  EXPECT_THAT(error_after("<action>", "<actions>"), HasSubstr("not well-formed"));
  EXPECT_THAT(error_after("<tool>void</tool>", "<tool><name>knife</name></tool>"), HasSubstr("<tool>: has no <class>"));
  // Each message leads with the file and a line.
  EXPECT_THAT(error_after("<name>put_on_top</name>", ""), ::testing::StartsWith("broken.xml:2: "));
}

}  // namespace
}  // namespace lam::adt
