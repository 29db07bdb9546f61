#include "lam/core/role_inference.hpp"

#include <gtest/gtest.h>

#include "fixtures.hpp"

namespace lam {
namespace {

using test::rels;

TEST(RoleInference, PutOnTopDemonstrationOfFigure3_6GivesTable3_1) {
  const std::vector<ObjectPairRelations> relations = {
      {"hand", "bottle", rels("NTTTN")},        {"hand", "table", rels("NNNNN")},
      {"hand", "bottle_holder", rels("NNNNN")}, {"bottle", "table", rels("TTNNN")},
      {"bottle", "bottle_holder", rels("NNNTT")}, {"table", "bottle_holder", rels("TTTTT")},
  };
  const InferredRoles roles = infer_roles(relations, {{"table", 0.0}, {"bottle_holder", 0.05}, {"bottle", 0.1}});
  const std::map<Role, std::string> table3_1 = {{Role::manipulator, "hand"},
                                                {Role::main, "bottle"},
                                                {Role::primary, "table"},
                                                {Role::secondary, "bottle_holder"},
                                                {Role::secondary_support, "table"}};
  EXPECT_EQ(roles.objects, table3_1);
}

TEST(RoleInference, InsertDemonstrationOfFigure3_7GivesTable3_1) {
  const std::vector<ObjectPairRelations> relations = {
      {"bottle", "table", rels("TTTTTTT")}, {"jar", "table", rels("TTTTTTT")},
      {"bottle_cap", "table", rels("TTTTTTT")}, {"knife", "table", rels("TTTTNNN")},
      {"hand", "table", rels("NTTNNNN")},  {"jar", "knife", rels("NNNNNTT")},
      {"hand", "knife", rels("NNTTTTN")},
  };
  const InferredRoles roles =
      infer_roles(relations, {{"table", 0.0}, {"jar", 0.06}, {"bottle", 0.1}, {"bottle_cap", 0.2}, {"knife", 0.01}});
  const std::map<Role, std::string> table3_1 = {{Role::manipulator, "hand"},
                                                {Role::main, "knife"},
                                                {Role::primary, "table"},
                                                {Role::secondary, "jar"},
                                                {Role::secondary_support, "table"}};
  EXPECT_EQ(roles.objects, table3_1);
  EXPECT_FALSE(roles.notes.empty());
}

TEST(RoleInference, AnObjectPokedWhereItLiesIsMainWithItsSupport) {
  // Poke: the hand touches the cup and lets go; the cup never leaves the table.
  const InferredRoles roles = infer_roles({{"hand", "cup", rels("NTN")}, {"cup", "table", rels("TTT")},
                                           {"hand", "table", rels("NNN")}});
  const std::map<Role, std::string> expected = {{Role::manipulator, "hand"}, {Role::main, "cup"}, {Role::main_support, "table"}};
  EXPECT_EQ(roles.objects, expected);
}

TEST(RoleInference, AnObjectPushedAwayFromAnotherLeavesItsPrimary) {
  const InferredRoles roles = infer_roles({{"hand", "apple", rels("NTTN")}, {"apple", "box", rels("TTNN")},
                                           {"apple", "table", rels("TTTT")}, {"box", "table", rels("TTTT")},
                                           {"hand", "box", rels("NNNN")}, {"hand", "table", rels("NNNN")}});
  const std::map<Role, std::string> expected = {
      {Role::manipulator, "hand"}, {Role::main, "apple"}, {Role::primary, "box"}, {Role::main_support, "table"}};
  EXPECT_EQ(roles.objects, expected);
}

TEST(RoleInference, AnObjectPutBackOnWhatItCameFromHasThatAsPrimaryAndSecondary) {
  // Pick and place: the apple leaves the table and comes back to it elsewhere.
  const InferredRoles roles = infer_roles({{"hand", "apple", rels("NTTTN")}, {"apple", "table", rels("TTNTT")},
                                           {"hand", "table", rels("NNNNN")}});
  const std::map<Role, std::string> expected = {
      {Role::manipulator, "hand"}, {Role::main, "apple"}, {Role::primary, "table"}, {Role::secondary, "table"}};
  EXPECT_EQ(roles.objects, expected);
}

// With a tool, main is defined with regard to the tool (thesis Table 2.1): the spoon the hand
// holds touches the bowl and leaves it; the hand never touches the bowl.
TEST(RoleInference, AStirredBowlIsMainAndTheSpoonHeldIsTheTool) {
  const InferredRoles roles = infer_roles({{"hand", "spoon", rels("NTTTN")}, {"spoon", "bowl", rels("NNTNN")},
                                           {"spoon", "table", rels("TNNNT")}, {"bowl", "table", rels("TTTTT")},
                                           {"hand", "bowl", rels("NNNNN")}, {"hand", "table", rels("NNNNN")}});
  const std::map<Role, std::string> expected = {
      {Role::manipulator, "hand"}, {Role::tool, "spoon"}, {Role::main, "bowl"}, {Role::main_support, "table"}};
  EXPECT_EQ(roles.objects, expected);
}

// The knife cuts the cucumber and meets the board under it: main is what it touched first.
TEST(RoleInference, ACutCucumberIsMainAndTheBoardItLiesOnItsSupport) {
  const InferredRoles roles =
      infer_roles({{"hand", "knife", rels("NTTTTTN")}, {"knife", "cucumber", rels("NNTTTNN")},
                   {"knife", "board", rels("NNNTNNN")}, {"knife", "table", rels("TNNNNNT")},
                   {"cucumber", "board", rels("TTTTTTT")}, {"board", "table", rels("TTTTTTT")},
                   {"hand", "cucumber", rels("NNNNNNN")}, {"hand", "board", rels("NNNNNNN")}},
                  {{"table", 0.0}, {"board", 0.01}, {"cucumber", 0.04}, {"knife", 0.01}});
  EXPECT_EQ(roles.objects.at(Role::tool), "knife");
  EXPECT_EQ(roles.objects.at(Role::main), "cucumber");
  EXPECT_EQ(roles.objects.at(Role::main_support), "board");
}

// What the hand carries and leaves touching something is put there, not used as a tool; what
// the hand itself touches is no tool's main.
TEST(RoleInference, AHeldObjectIsNoToolWhereItStaysOrWhereTheHandTouchesToo) {
  const InferredRoles put = infer_roles({{"hand", "cube", rels("NTTN")}, {"cube", "box", rels("NNTT")},
                                         {"cube", "table", rels("TNNN")}, {"hand", "box", rels("NNNN")}});
  EXPECT_FALSE(put.objects.count(Role::tool));
  EXPECT_EQ(put.objects.at(Role::main), "cube");
  const InferredRoles touched = infer_roles({{"hand", "spoon", rels("NTTTN")}, {"spoon", "bowl", rels("NNTNN")},
                                             {"hand", "bowl", rels("NNTNN")}, {"spoon", "table", rels("TNNNT")}});
  EXPECT_FALSE(touched.objects.count(Role::tool));
}

TEST(RoleInference, WithoutAnNTNRelationNoRolesAreFound) {
  const InferredRoles roles = infer_roles({{"a", "b", rels("TTT")}, {"b", "c", rels("NNN")}});
  EXPECT_TRUE(roles.objects.empty());
  ASSERT_EQ(roles.notes.size(), 1u);
}

}  // namespace
}  // namespace lam
