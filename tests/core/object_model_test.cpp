// The typed object model (docs/dsl.md, classes): a class's shape read once into its geometry, and
// an object's properties resolved from its class chain and the scene's overrides, with what
// cannot be simulated refused by name.

#include "lam/core/object_model.hpp"

#include <gtest/gtest.h>

namespace lam {
namespace {

Value length(double m) { return Value{Quantity{m, Dimension::length}}; }
Value number(double x) { return Value{Quantity{x, Dimension::none}}; }
Value lengths(double x, double y, double z) {
  return Value{Vector{{{x, Dimension::length}, {y, Dimension::length}, {z, Dimension::length}}}};
}
Value call(const std::string& name, std::vector<Argument> args) { return Value{CallBox(Call{name, std::move(args)})}; }

ObjectShape shape_of(const Value& v) { return ObjectShape::from(*v.call()); }

TEST(ObjectShape, ABoxsHandleSticksOutOfItsMinusXEndAndMakesItLieAlongX) {
  // The orange spoon: a 5 × 5.8 cm head and a 12 cm handle.
  const ObjectShape s = shape_of(call("box", {{"size", lengths(0.05, 0.058, 0.012)}, {"handle", lengths(0.12, 0.024, 0.01)}}));
  EXPECT_TRUE(s.half_extents().isApprox(Eigen::Vector3d(0.025, 0.029, 0.006)));
  ASSERT_TRUE(s.handle_centre());
  // Its middle 6 cm beyond the head's end, its bottom 2 mm over the head's.
  EXPECT_TRUE(s.handle_centre()->isApprox(Eigen::Vector3d(-0.085, 0.0, -0.006 + 0.005 + 0.002)));
  EXPECT_TRUE(s.bounds_half_extents().isApprox(Eigen::Vector3d(0.085, 0.029, 0.006)));
  EXPECT_TRUE(s.bounds_centre().isApprox(Eigen::Vector3d(-0.06, 0.0, 0.0)));
  EXPECT_TRUE(s.elongated());
  EXPECT_TRUE(s.flat_top());
}

TEST(ObjectShape, AVesselsHandleSticksOutOfItsSideFlushWithTheRim) {
  // The red scoop: 3.5 cm across the middle, 5 cm high, a 14 cm handle 1.2 cm thick.
  const ObjectShape s = shape_of(call("vessel", {{"radius", length(0.035)}, {"height", length(0.05)}, {"wall", length(0.003)},
                                                 {"handle", lengths(0.14, 0.024, 0.012)}}));
  ASSERT_TRUE(s.handle_centre());
  EXPECT_TRUE(s.handle_centre()->isApprox(Eigen::Vector3d(-0.035 - 0.07, 0.0, 0.025 - 0.006)));
  EXPECT_TRUE(s.bounds_half_extents().isApprox(Eigen::Vector3d(0.105, 0.035, 0.025)));
  EXPECT_TRUE(s.bounds_centre().isApprox(Eigen::Vector3d(-0.07, 0.0, 0.0)));
  EXPECT_TRUE(s.elongated());  // its heading is seen from its handle to its head
  EXPECT_DOUBLE_EQ(s.inner_radius(), 0.032);
}

TEST(ObjectShape, ElongatedIsAlongXOnly) {
  EXPECT_TRUE(shape_of(call("capsule", {{"radius", length(0.02)}, {"length", length(0.18)}})).elongated());
  EXPECT_TRUE(shape_of(call("box", {{"size", lengths(0.26, 0.1, 0.02)}})).elongated());    // 2.6 × as long as wide
  EXPECT_FALSE(shape_of(call("box", {{"size", lengths(0.24, 0.1, 0.02)}})).elongated());   // 2.4 ×
  EXPECT_FALSE(shape_of(call("box", {{"size", lengths(0.02, 0.1, 0.3)}})).elongated());    // long across, or up
  // A standing cylinder is long, but along z: nothing to see its heading by.
  EXPECT_FALSE(shape_of(call("cylinder", {{"radius", length(0.01)}, {"length", length(0.2)}})).elongated());
}

TEST(ObjectShape, ExtentsOfEachShape) {
  const ObjectShape capsule = shape_of(call("capsule", {{"radius", length(0.02)}, {"length", length(0.18)}}));
  EXPECT_TRUE(capsule.half_extents().isApprox(Eigen::Vector3d(0.11, 0.02, 0.02)));  // lying along x
  EXPECT_FALSE(capsule.flat_top());
  const ObjectShape cylinder = shape_of(call("cylinder", {{"radius", length(0.03)}, {"length", length(0.1)}}));
  EXPECT_TRUE(cylinder.half_extents().isApprox(Eigen::Vector3d(0.03, 0.03, 0.05)));
  const ObjectShape ball = shape_of(call("sphere", {{"radius", length(0.04)}}));
  EXPECT_TRUE(ball.half_extents().isApprox(Eigen::Vector3d::Constant(0.04)));
  EXPECT_FALSE(ball.flat_top());
  const ObjectShape cup = shape_of(call("vessel", {{"radius", length(0.045)}, {"height", length(0.09)}, {"wall", length(0.004)}}));
  EXPECT_TRUE(cup.half_extents().isApprox(Eigen::Vector3d(0.045, 0.045, 0.045)));
  EXPECT_NEAR(cup.inner_radius(), 0.041, 1e-12);
  EXPECT_EQ(cup.name(), "vessel");
  EXPECT_EQ(ball.inner_radius(), 0.0);
}

TEST(ObjectShape, RefusesWhatItCannotRead) {
  EXPECT_THROW(shape_of(call("cone", {{"radius", length(0.02)}})), std::invalid_argument);
  EXPECT_THROW(shape_of(call("sphere", {})), std::invalid_argument);
  EXPECT_THROW(shape_of(call("box", {{"size", length(0.1)}})), std::invalid_argument);
}

ClassLibrary kitchen() {
  ClassLibrary lib;
  lib.add({"round_fruit", "", {{"grasp", Value{Symbol{"power"}}}, {"friction", number(0.6)}}});
  lib.add({"red_apple", "round_fruit",
           {{"shape", call("sphere", {{"radius", length(0.04)}})}, {"mass", Value{Quantity{0.18, Dimension::mass}}},
            {"color", Value{Text{"#c0392b"}}}, {"cut_resistance", Value{Quantity{3500, Dimension::stiffness}}}}});
  lib.add({"knife", "", {{"grasp", Value{Symbol{"precision"}}}, {"frame", call("grip", {{"at", lengths(-0.07, 0, 0)}})}}});
  lib.add({"red_knife", "knife", {{"shape", call("box", {{"size", lengths(0.24, 0.024, 0.012)}})}}});
  lib.add({"liquid", "", {{"friction", number(0.1)}}});
  lib.add({"dressing", "liquid", {{"shape", call("sphere", {{"radius", length(0.006)}})}, {"particles", number(16)}}});
  lib.add({"lid", "", {{"shape", call("cylinder", {{"radius", length(0.026)}, {"length", length(0.012)}})},
                       {"thread_pitch", length(0.004)}, {"thread_turns", number(0.25)}}});
  return lib;
}

SceneObject object(const std::string& cls, std::map<std::string, Value> overrides = {}) {
  return {cls + "1", cls, {0.5, 0.0}, std::nullopt, std::move(overrides)};
}

TEST(ObjectModel, ResolvesTheClassChainAndTheScenesOverrides) {
  const ClassLibrary lib = kitchen();
  const ObjectModel apple = object_model(object("red_apple"), lib);
  EXPECT_EQ(apple.shape.kind, ObjectShape::Kind::sphere);
  EXPECT_DOUBLE_EQ(apple.mass, 0.18);
  EXPECT_DOUBLE_EQ(apple.friction, 0.6);  // from round_fruit
  EXPECT_EQ(apple.grasp, "power");
  EXPECT_EQ(apple.color, "#c0392b");
  EXPECT_EQ(apple.cut_resistance, 3500);
  EXPECT_FALSE(apple.blade);
  EXPECT_FALSE(apple.liquid());
  const ObjectModel heavy = object_model(object("red_apple", {{"mass", Value{Quantity{0.3, Dimension::mass}}}}), lib);
  EXPECT_DOUBLE_EQ(heavy.mass, 0.3);

  const ObjectModel knife = object_model(object("red_knife"), lib);
  EXPECT_TRUE(knife.blade);
  ASSERT_TRUE(knife.frame);
  EXPECT_EQ(knife.frame->name, "grip");
  EXPECT_TRUE(knife.frame->at.isApprox(Eigen::Vector3d(-0.07, 0, 0)));
  EXPECT_DOUBLE_EQ(knife.mass, ObjectModel::kDefaultMass);
  EXPECT_DOUBLE_EQ(knife.friction, ObjectModel::kDefaultFriction);
  EXPECT_FALSE(knife.cut_resistance);

  const ObjectModel dressing = object_model(object("dressing"), lib);
  EXPECT_TRUE(dressing.liquid());
  EXPECT_EQ(dressing.particles, 16);
  const ObjectModel lid = object_model(object("lid"), lib);
  ASSERT_TRUE(lid.thread);
  EXPECT_DOUBLE_EQ(lid.thread->pitch, 0.004);
  EXPECT_DOUBLE_EQ(lid.thread->turns, 0.25);
}

void expect_refused(const SceneObject& o, const ClassLibrary& lib, const std::string& why) {
  try {
    object_model(o, lib);
    ADD_FAILURE() << o.name << " was not refused";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(e.what(), "object " + o.name + ": " + why);
  }
}

TEST(ObjectModel, RefusesWhatCannotBeSimulatedByName) {
  const ClassLibrary lib = kitchen();
  expect_refused(object("round_fruit"), lib, "its class round_fruit has no shape");
  expect_refused(object("dressing", {{"particles", number(2.5)}}), lib, "particles = 2.5 must be a whole number from 1 to 500");
  expect_refused(object("dressing", {{"particles", number(501)}}), lib, "particles = 501 must be a whole number from 1 to 500");
  expect_refused(object("red_knife", {{"particles", number(4)}}), lib, "a class with particles needs shape = sphere(radius = …)");
  expect_refused(object("dressing", {{"break_force", Value{Quantity{5, Dimension::force}}}}), lib,
                 "break_force needs a solid object, not a liquid");
  expect_refused(object("red_apple", {{"thread_pitch", length(0.004)}}), lib, "a thread needs both thread_pitch and thread_turns");
  expect_refused(object("lid", {{"thread_turns", number(0)}}), lib, "thread_pitch and thread_turns must be above 0");
  expect_refused(object("dressing", {{"thread_pitch", length(0.004)}, {"thread_turns", number(1)}}), lib,
                 "a thread needs a solid object, not a liquid");
  expect_refused(object("red_apple", {{"shape", call("cone", {})}}), lib,
                 "there is no shape 'cone' (box, sphere, cylinder, capsule, vessel)");
}

TEST(ObjectModel, ClassShapeIsAbsentForACategory) {
  const ClassLibrary lib = kitchen();
  EXPECT_FALSE(class_shape("round_fruit", lib));
  ASSERT_TRUE(class_shape("red_apple", lib));
  EXPECT_EQ(class_shape("red_apple", lib)->kind, ObjectShape::Kind::sphere);
}

}  // namespace
}  // namespace lam
