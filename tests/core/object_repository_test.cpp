// The repository of objects, attributes and roles (thesis 4.3, ROAR): which present object takes a
// missing one's place, by the campaigns' evidence where there is some and by the class otherwise.

#include "lam/core/object_repository.hpp"

#include <gtest/gtest.h>

namespace lam {
namespace {

Value length(double m) { return Value{Quantity{m, Dimension::length}}; }
Value shape(const std::string& name, std::vector<Argument> args) { return Value{CallBox(Call{name, std::move(args)})}; }

void add(ClassLibrary& lib, const std::string& name, const std::string& parent, std::map<std::string, Value> props) {
  lib.add({name, parent, std::move(props)});
}

/// A few of the library's classes, written out: two long fruits, a jar, a spoon, a knife, a bottle.
ClassLibrary kitchen() {
  ClassLibrary lib;
  add(lib, "long_fruit", "", {{"grasp", Value{Symbol{"precision"}}}});
  add(lib, "container", "", {{"grasp", Value{Symbol{"power"}}}, {"capacity", Value{Quantity{2, Dimension::mass}}}});
  add(lib, "spoon", "", {{"grasp", Value{Symbol{"precision"}}}});
  add(lib, "knife", "", {{"grasp", Value{Symbol{"precision"}}}});
  add(lib, "bottle", "", {{"grasp", Value{Symbol{"power"}}}, {"capacity", Value{Quantity{0.75, Dimension::mass}}}});
  const auto capsule = [](double r, double l) { return shape("capsule", {{"radius", length(r)}, {"length", length(l)}}); };
  const auto vessel = [](double r, double h) { return shape("vessel", {{"radius", length(r)}, {"height", length(h)}, {"wall", length(0.003)}}); };
  const auto box = [](double x, double y, double z) {
    return shape("box", {{"size", Value{Vector{{{x, Dimension::length}, {y, Dimension::length}, {z, Dimension::length}}}}}});
  };
  const Value cuttable{Quantity{3000, Dimension::stiffness}};
  add(lib, "cucumber", "long_fruit", {{"shape", capsule(0.022, 0.2)}, {"mass", Value{Quantity{0.3, Dimension::mass}}}, {"cut_resistance", cuttable}});
  add(lib, "banana", "long_fruit", {{"shape", capsule(0.018, 0.15)}, {"mass", Value{Quantity{0.15, Dimension::mass}}}, {"cut_resistance", cuttable}});
  add(lib, "jar", "container", {{"shape", vessel(0.024, 0.1)}, {"mass", Value{Quantity{0.6, Dimension::mass}}}});
  add(lib, "orange_spoon", "spoon", {{"shape", box(0.17, 0.058, 0.012)}, {"mass", Value{Quantity{0.04, Dimension::mass}}}});
  add(lib, "yellow_knife", "knife", {{"shape", box(0.24, 0.024, 0.012)}, {"mass", Value{Quantity{0.09, Dimension::mass}}}});
  add(lib, "glass_bottle", "bottle", {{"shape", vessel(0.035, 0.22)}, {"mass", Value{Quantity{0.45, Dimension::mass}}}});
  return lib;
}

const std::vector<ObjectUse> kCucumberInTheSalad{{"put_on_top", "main"}, {"cut", "main"}, {"unload", "load"}};

TEST(ObjectRepository, FactsComeFromTheClassAndItsParents) {
  const ClassLibrary lib = kitchen();
  const ObjectRepository roar(lib, {});
  const ClassFacts banana = roar.facts("banana");
  EXPECT_EQ(banana.category, "long_fruit");
  EXPECT_EQ(banana.shape, "capsule");
  EXPECT_EQ(banana.grasp, "precision") << "inherited";
  EXPECT_TRUE(banana.cuttable);
  EXPECT_TRUE(banana.elongated());
  EXPECT_NEAR(banana.size.x(), 0.15 + 2 * 0.018, 1e-9);
  const ClassFacts jar = roar.facts("jar");
  EXPECT_TRUE(jar.carries);
  EXPECT_TRUE(jar.open);
  EXPECT_FALSE(jar.cuttable);
}

TEST(ObjectRepository, TheBananaTakesTheCucumbersPlaceAndTheJarDoesNot) {
  // Thesis Figures 4.8–4.9, by the classes alone.
  const ClassLibrary lib = kitchen();
  const ObjectRepository roar(lib, {});
  const auto ranked = roar.rank("cucumber", kCucumberInTheSalad, {{"jar1", "jar"}, {"banana1", "banana"}});
  ASSERT_EQ(ranked.size(), 2u);
  EXPECT_EQ(ranked[0].object, "banana1");
  EXPECT_TRUE(ranked[0].acceptable);
  for (const UseJudgement& j : ranked[0].uses) EXPECT_FALSE(j.from_campaigns);
  EXPECT_EQ(ranked[1].object, "jar1");
  EXPECT_FALSE(ranked[1].acceptable);
  EXPECT_GT(roar.similarity("cucumber", "banana").first, 0.9);
  EXPECT_LT(roar.similarity("cucumber", "jar").first, ObjectRepository::kAcceptable);
  EXPECT_DOUBLE_EQ(roar.similarity("banana", "banana").first, 1.0);
}

TEST(ObjectRepository, TheKnifeStirsForTheSpoonAndTheBottleDoesNot) {
  // Thesis Figures 4.10–4.11: a tool replaced.
  const ClassLibrary lib = kitchen();
  const ObjectRepository roar(lib, {});
  const auto ranked = roar.rank("orange_spoon", {{"stir", "tool"}}, {{"bottle1", "glass_bottle"}, {"knife1", "yellow_knife"}});
  ASSERT_EQ(ranked.size(), 2u);
  EXPECT_EQ(ranked[0].object, "knife1");
  EXPECT_TRUE(ranked[0].acceptable);
  EXPECT_FALSE(ranked[1].acceptable);
}

TEST(ObjectRepository, CampaignEvidenceDecidesWhereThereIsSome) {
  const ClassLibrary lib = kitchen();
  // The banana failed every cut it was tried in: for the cut it is no cucumber, however alike.
  const ObjectRepository failed(lib, {{"banana", "cut", "main", 0, 5}});
  const auto ranked = failed.rank("cucumber", kCucumberInTheSalad, {{"banana1", "banana"}});
  ASSERT_EQ(ranked.size(), 1u);
  EXPECT_FALSE(ranked[0].acceptable);
  EXPECT_TRUE(ranked[0].uses[1].from_campaigns);
  EXPECT_EQ(ranked[0].uses[1].basis, "afforded cut as main in 0 of 5 campaign trials");
  EXPECT_FALSE(ranked[0].uses[0].from_campaigns) << "put_on_top was not tried: the class decides";
  // Evidence from several campaigns adds up, and its likelihood follows Laplace's rule.
  const ObjectRepository tried(lib, {{"banana", "cut", "main", 3, 3}, {"banana", "cut", "main", 3, 3}});
  ASSERT_NE(tried.evidence("banana", {"cut", "main"}), nullptr);
  EXPECT_EQ(tried.evidence("banana", {"cut", "main"})->trials, 6);
  const auto again = tried.rank("cucumber", {{"cut", "main"}}, {{"banana1", "banana"}});
  EXPECT_DOUBLE_EQ(again[0].likelihood, 7.0 / 8.0);
  // A knife that stirred in the campaigns beats a spoon only alike by its class.
  const ObjectRepository stirred(lib, {{"yellow_knife", "stir", "tool", 9, 10}});
  const auto tools = stirred.rank("orange_spoon", {{"stir", "tool"}}, {{"knife1", "yellow_knife"}});
  EXPECT_TRUE(tools[0].uses[0].from_campaigns);
  EXPECT_NEAR(tools[0].likelihood, 10.0 / 12.0, 1e-12);
}

}  // namespace
}  // namespace lam
