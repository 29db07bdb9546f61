// The object classes of actions/objects.act (docs/dsl.md).

#include <gtest/gtest.h>

#include "lam/dsl/load.hpp"

namespace lam {
namespace {

const ClassLibrary& classes() {
  static const dsl::LoadResult result = [] {
    dsl::LoadOptions options;
    options.act_path = {"actions", "robots"};
    options.with_std = true;
    return dsl::load_files({}, options);
  }();
  return result.program.classes;
}

double number(std::string_view cls, std::string_view property) {
  const Value* v = classes().property(cls, property);
  if (!v || !v->quantity()) throw std::runtime_error(std::string(cls) + " has no " + std::string(property));
  return v->quantity()->value;
}
const Call& shape(std::string_view cls) { return *classes().property(cls, "shape")->call(); }
double shape_arg(std::string_view cls, std::string_view arg) { return shape(cls).arg(arg)->quantity()->value; }

TEST(Objects, EveryClassOfTheContractExistsWithShapeAndMass) {
  for (const char* base : {"round_fruit", "long_fruit", "cup", "cube", "container", "plate", "knife", "spoon",
                           "board", "bottle", "table"})
    EXPECT_NE(classes().find(base), nullptr) << base;
  for (const char* cls : {"red_apple", "green_apple", "orange", "cucumber", "eggplant", "zucchini", "banana",
                          "carrot", "yellow_cup", "blue_cup", "orange_bucket", "white_bowl", "box", "small_cube",
                          "plate_white", "green_plate", "gray_board", "yellow_knife", "red_knife", "black_spoon",
                          "orange_spoon", "cutting_board", "glass_bottle", "kitchen_table"}) {
    ASSERT_NE(classes().find(cls), nullptr) << cls;
    EXPECT_NE(classes().property(cls, "shape"), nullptr) << cls;
    EXPECT_GT(number(cls, "mass"), 0.0) << cls;
    EXPECT_GT(number(cls, "friction"), 0.0) << cls;
  }
}

TEST(Objects, SizesAndMassesAreRealistic) {
  EXPECT_NEAR(2 * shape_arg("red_apple", "radius"), 0.08, 0.005);  // about 8 cm
  EXPECT_GE(number("red_apple", "mass"), 0.150);
  EXPECT_LE(number("red_apple", "mass"), 0.200);
  // A cucumber: 20–25 cm long (capsule: cylinder plus two half spheres), about 4 cm thick.
  const double length = shape_arg("cucumber", "length") + 2 * shape_arg("cucumber", "radius");
  EXPECT_GE(length, 0.20);
  EXPECT_LE(length, 0.25);
  EXPECT_NEAR(2 * shape_arg("cucumber", "radius"), 0.04, 0.005);
  EXPECT_EQ(shape("yellow_cup").name, "vessel");  // a cup with walls
  EXPECT_GT(shape_arg("yellow_cup", "wall"), 0.0);
}

TEST(Objects, GraspTypesFollowFigure2_9) {
  for (const char* round : {"red_apple", "green_apple", "orange", "yellow_cup", "box"})
    EXPECT_EQ(classes().property(round, "grasp")->symbol()->name, "power") << round;
  for (const char* elongated : {"cucumber", "banana", "zucchini", "yellow_knife", "black_spoon"})
    EXPECT_EQ(classes().property(elongated, "grasp")->symbol()->name, "precision") << elongated;
}

TEST(Objects, CuttableAndContainerPropertiesAreThereForThePhysics) {
  EXPECT_LT(number("cucumber", "cut_resistance"), number("red_apple", "cut_resistance"));
  EXPECT_LT(number("banana", "cut_resistance"), number("carrot", "cut_resistance"));
  EXPECT_EQ(classes().property("yellow_cup", "cut_resistance"), nullptr);  // cups are not cuttable
  EXPECT_EQ(classes().property("box", "cut_resistance"), nullptr);
  EXPECT_GT(number("white_bowl", "capacity"), 0.0);
  EXPECT_GT(number("cutting_board", "capacity"), 0.0);
}

}  // namespace
}  // namespace lam
