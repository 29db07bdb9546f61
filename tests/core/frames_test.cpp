// Object frames (thesis 2.1.2.3, P_goal = P_obj · T_off): the points a primitive aims at, with the
// object's own axes, from its perceived shape and its class's declared frame.

#include "lam/core/frames.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace lam {
namespace {

PerceivedObject spoon() {  // head at (0.5, 0.2, 0.006), its handle 8.5 cm towards -y: it points +y
  PerceivedObject o;
  o.name = "spoon1";
  o.position = {0.5, 0.2, 0.006};
  o.top = 0.012;
  o.bottom = 0.0;
  o.handle = Eigen::Vector3d(0.5, 0.115, 0.007);
  o.yaw = 0.3;  // the major axis vision measured: the handle's way wins
  return o;
}

TEST(Frames, EveryShapeHasCentreTopAndBottomWithItsOwnAxes) {
  PerceivedObject box;
  box.position = {0.4, -0.1, 0.05};
  box.top = 0.10;  // no bottom reported: as far below the centre as the top is above
  for (const char* name : {"center", "top", "bottom"}) ASSERT_TRUE(object_frame(box, name)) << name;
  EXPECT_EQ(object_frame(box, "center")->origin, box.position);
  EXPECT_DOUBLE_EQ(object_frame(box, "top")->origin.z(), 0.10);
  EXPECT_DOUBLE_EQ(object_frame(box, "bottom")->origin.z(), 0.0);
  EXPECT_DOUBLE_EQ(object_frame(box, "top")->heading, 0.0);  // no major axis: the world's x
  EXPECT_FALSE(object_frame(box, "handle"));                  // it has none
  EXPECT_FALSE(object_frame(box, "grip"));
  box.yaw = 0.5;
  EXPECT_DOUBLE_EQ(object_frame(box, "center")->heading, 0.5);  // an elongated object: its major axis
}

TEST(Frames, AnObjectWithAHandlePointsFromItsHandleToItsHead) {
  const PerceivedObject o = spoon();
  EXPECT_NEAR(own_heading(o), M_PI / 2, 1e-12);
  EXPECT_EQ(object_frame(o, "handle")->origin, *o.handle);
  EXPECT_EQ(object_frame(o, "head")->origin, o.position);
  // An offset in the frame's axes: 2 cm forward along the spoon is +y in the world.
  const Eigen::Vector3d ahead = object_frame(o, "head")->direction({0.02, 0.0, 0.01});
  EXPECT_NEAR(ahead.x(), 0.0, 1e-12);
  EXPECT_NEAR(ahead.y(), 0.02, 1e-12);
  EXPECT_NEAR(ahead.z(), 0.01, 1e-12);
}

TEST(Frames, ADeclaredFrameTurnsWithTheObject) {
  PerceivedObject knife;
  knife.position = {0.45, -0.25, 0.006};
  knife.top = 0.012;
  knife.yaw = M_PI / 2;  // lying along y
  const DeclaredFrame grip{"grip", {-0.07, 0.0, 0.0}};
  const auto f = object_frame(knife, "grip", grip);
  ASSERT_TRUE(f);
  EXPECT_NEAR(f->origin.x(), 0.45, 1e-12);
  EXPECT_NEAR(f->origin.y(), -0.32, 1e-12);  // 7 cm behind its middle, along its own x
  EXPECT_NEAR(f->origin.z(), 0.006, 1e-12);
  EXPECT_EQ(frame_names(knife, grip), (std::vector<std::string>{"center", "top", "bottom", "rest", "grip"}));
}

}  // namespace
}  // namespace lam
