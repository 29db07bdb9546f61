// Mechanisms of the ODE simulation that classes declare (docs/simulation.md): parts joined to
// their whole until the load breaks them (`break_force`), lids on threads (`thread_pitch`,
// `thread_turns`), and vessels on handles that carry a load (a scoop). Each is driven here by the hand, as an action would, and judged by where the
// objects end.

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "ode_world.hpp"

namespace lam {
namespace {

using sim_test::grasp_and_lift;
using sim_test::move_to;
using sim_test::run;
using sim_test::world;

constexpr double kDeg = M_PI / 180.0;

double height(sim::OdeBackend& b, const std::string& object) { return b.object_pose(object)->position.z(); }

// A 400 g box (3.9 N) hangs from a part glued on its top when the part is lifted: a joint that
// breaks at 3.5 N lets it go, one that breaks at 6 N carries it. (The torques of the box tipping
// off its edge are allowed here: this is the force's threshold.)
TEST(OdeBonds, APartLiftedBreaksOffItsWholeAboveItsThresholdAndNotBelow) {
  for (const double threshold : {3.5, 6.0}) {
    auto w = world(fmt::format("object whole : box at (0.5, 0.05)\n"
                               "object part : glued_cube at (0.5, 0.05) {{ break_force = {} N; break_torque = 1 Nm }}",
                               threshold));
    sim::OdeBackend& b = w->backend;
    const double whole_at = height(b, "whole");
    const auto r = grasp_and_lift(*w, "part", "precision", 0.10, 0.5);
    ASSERT_TRUE(r.held_at_end) << threshold << " N";
    EXPECT_NEAR(r.lifted, 0.10, 0.015) << threshold << " N";
    if (threshold < 3.92) {
      EXPECT_NEAR(height(b, "whole"), whole_at, 0.005) << "broken off at " << threshold << " N, the box stays";
      EXPECT_GT(b.perception().surface_distance("part", "whole"), 0.05);
    } else {
      EXPECT_GT(height(b, "whole") - whole_at, 0.08) << "held at " << threshold << " N, the box comes along";
    }
  }
}

TEST(OdeBonds, APartThatTouchesNothingIsRefused) {
  try {
    world("object part : glued_cube at (0.5, 0.05)");
    FAIL() << "loaded";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("object part: break_force makes it a part of what it touches"), std::string::npos)
        << e.what();
  }
}

/// Turns the hand about the vertical by `angle`, a quarter turn at most at a time.
void turn_hand(sim::OdeBackend& b, double angle) {
  const int steps = static_cast<int>(std::ceil(std::abs(angle) / (90 * kDeg)));
  for (int k = 0; k < steps; ++k) {
    motion::Pose p = b.arm().pose();
    p.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(angle / steps, Eigen::Vector3d::UnitZ())) * p.orientation;
    move_to(b, p, 1.0, 0.2);
  }
}

/// Grasps the lid on the jar with the precision pinch (not lifting it), turns it, and lifts.
struct Turned {
  double jar_rose = 0.0, lid_rose = 0.0;
};
Turned turn_and_lift(double angle) {
  auto w = world("object jar : jar at (0.5, 0.05)\nobject lid : jar_lid at (0.5, 0.05)");
  sim::OdeBackend& b = w->backend;
  const double jar_at = height(b, "jar"), lid_at = height(b, "lid");
  const auto r = grasp_and_lift(*w, "lid", "precision", 0.0, 0.2);
  EXPECT_TRUE(r.held_at_end);
  turn_hand(b, angle);
  motion::Pose up = b.arm().pose();
  up.position.z() += 0.10;
  move_to(b, up, 1.5, 0.5);
  return {height(b, "jar") - jar_at, height(b, "lid") - lid_at};
}

// A quarter turn anticlockwise frees the jar's lid (its thread_turns): 50° does not, and lifting
// the lid then lifts the jar; turned the other way (tighter) it stays screwed on.
TEST(OdeThreads, ALidComesOffAfterItsTurnsAndNotBefore) {
  const Turned part = turn_and_lift(50 * kDeg);
  EXPECT_GT(part.jar_rose, 0.08) << "turned 50°: still screwed on, the jar comes along";
  const Turned tighter = turn_and_lift(-90 * kDeg);
  EXPECT_GT(tighter.jar_rose, 0.08) << "turned tighter: still on";
  const Turned out = turn_and_lift(200 * kDeg);
  EXPECT_LT(out.jar_rose, 0.005) << "turned out: the jar stays";
  EXPECT_GT(out.lid_rose, 0.08);
}

// A free lid set on the jar and turned the tightening way catches the thread and holds the jar.
TEST(OdeThreads, ALidSetOnAJarAndTurnedClockwiseIsScrewedOn) {
  auto w = world("object jar : jar at (0.5, 0.05)\nobject lid : jar_lid at (0.45, -0.15)");
  sim::OdeBackend& b = w->backend;
  const double jar_at = height(b, "jar");
  const auto r = grasp_and_lift(*w, "lid", "precision", 0.12, 0.2);
  ASSERT_TRUE(r.held_at_end);
  // Over the jar, and down until the lid sits on its rim.
  const Eigen::Vector3d jar = b.object_pose("jar")->position;
  const Eigen::Vector3d in_hand = b.arm().pose().position - b.object_pose("lid")->position;
  motion::Pose p = b.arm().pose();
  p.position = Eigen::Vector3d(jar.x(), jar.y(), p.position.z());
  move_to(b, p, 2.0, 0.3);
  p.position.z() = jar.z() + 0.05 + 0.0075 + in_hand.z() - 0.002;
  move_to(b, p, 1.5, 0.3);
  turn_hand(b, -200 * kDeg);
  p = b.arm().pose();
  p.position.z() += 0.10;
  move_to(b, p, 1.5, 0.5);
  EXPECT_GT(height(b, "jar") - jar_at, 0.08) << "screwed on, the jar comes along";
}

// Load: a scoop taken by its handle carries the apricot lying in it; tipped head down and over,
// it spills it onto the table (nothing holds a load in a vessel but its walls).
TEST(OdeLoads, AScoopCarriesWhatLiesInItAndTippedOverSpillsIt) {
  auto w = world("object scoop : red_scoop at (0.52, 0.05)\nobject apricot : apricot at (0.52, 0.05)");
  sim::OdeBackend& b = w->backend;
  const double apricot_at = height(b, "apricot");
  const auto r = grasp_and_lift(*w, "scoop", "precision", 0.10, 0.5);
  ASSERT_TRUE(r.held_at_end);
  EXPECT_NEAR(height(b, "apricot") - apricot_at, 0.10, 0.015) << "carried in the scoop";
  const Eigen::Vector3d across = b.object_pose("scoop")->orientation * Eigen::Vector3d::UnitY();
  for (int k = 0; k < 3; ++k) {  // head down and on over, 150°
    motion::Pose p = b.arm().pose();
    p.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(50 * kDeg, across)) * p.orientation;
    move_to(b, p, 2.0, 0.5);
  }
  run(b, 1.0);
  EXPECT_EQ(b.attached(), "scoop");
  const Eigen::Vector3d mouth = b.object_pose("scoop")->orientation * Eigen::Vector3d::UnitZ();
  EXPECT_LT(mouth.z(), -0.3) << "tipped over: its opening faces (" << mouth.transpose() << ")";
  EXPECT_LT(height(b, "apricot"), apricot_at + 0.01) << "spilled onto the table";
}

}  // namespace
}  // namespace lam
