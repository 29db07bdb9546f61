// The kinematic backend: the arm reaches commanded poses but not through objects, a closing hand
// grips what is between its fingers, objects rest on what is below them, vision reports them.

#include "kinematic_backend.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "lam/dsl/load.hpp"

namespace lam::kinematic {
namespace {

constexpr double kDt = 0.001;

struct World {
  dsl::LoadResult program;
  KinematicBackend backend;

  explicit World(const std::string& scene_items) {
    dsl::LoadOptions options;
    options.act_path = {"actions", "robots"};
    program = dsl::load_source("import \"std.act\"\nscene s {\n  robot lwr_sdh\n" + scene_items + "\n}\n", "world.act", options);
    std::string text;
    for (const auto& d : program.diagnostics) text += dsl::format(d);
    if (!program.ok()) throw std::runtime_error(text);
    backend.load({&program.program.scenes.at("s"), &program.program.classes, &program.program.robots.at("lwr_sdh"), 1});
  }
  /// Moves the hand to p over the given seconds (straight, at constant speed).
  void move_to(const Eigen::Vector3d& p, double seconds = 1.0) {
    const Eigen::Vector3d from = backend.arm().pose().position;
    const int n = static_cast<int>(seconds / kDt);
    for (int k = 1; k <= n; ++k) {
      motion::Pose goal = backend.arm().pose();
      goal.position = from + (p - from) * (static_cast<double>(k) / n);
      backend.arm().command_pose(goal);
      backend.step(kDt);
    }
  }
  void close_hand(double seconds = 1.0) {
    backend.hand().command_velocities(std::vector<double>(7, 0.8), HandDriver::Motion::closing);
    for (int k = 0; k < static_cast<int>(seconds / kDt); ++k) backend.step(kDt);
  }
  void open_hand(double seconds = 1.0) {
    backend.hand().command_velocities(std::vector<double>(7, -0.8), HandDriver::Motion::opening);
    for (int k = 0; k < static_cast<int>(seconds / kDt); ++k) backend.step(kDt);
  }
};

TEST(KinematicBackend, ObjectsRestOnWhatIsBelowThem) {
  World w("object box1 : box at (0.55, 0.1)\nobject apple : red_apple at (0.55, 0.1)\nobject cup : yellow_cup at (0.4, -0.2)");
  EXPECT_NEAR(w.backend.body("box1")->position.z(), 0.05, 1e-9);   // a 10 cm box on the table top
  EXPECT_NEAR(w.backend.body("apple")->position.z(), 0.14, 1e-9);  // an 8 cm apple on the box
  EXPECT_EQ(w.backend.support_of("apple"), "box1");
  EXPECT_EQ(w.backend.support_of("box1"), "table");
  EXPECT_EQ(w.backend.perception().surface_distance("apple", "box1"), 0.0);
  EXPECT_GT(w.backend.perception().surface_distance("apple", "cup"), 0.1);
}

TEST(KinematicBackend, DroppedWithItsCentreOverABowlItTipsInOverTheRim) {
  World w("object cucumber : cucumber at (0.4, -0.2)\nobject bowl : salad_bowl at (0.6, 0.35)");
  w.move_to({0.4, -0.2, 0.2});
  w.move_to({0.4, -0.2, 0.02});
  w.close_hand();
  ASSERT_EQ(w.backend.held(), "cucumber");
  w.move_to({0.52, 0.35, 0.25}, 2.0);  // centre 8 cm off the bowl's: one end is over the rim
  w.open_hand();
  EXPECT_EQ(w.backend.support_of("cucumber"), "bowl");
  const Body& c = *w.backend.body("cucumber");
  const Body& b = *w.backend.body("bowl");
  EXPECT_LE(c.position.x() - c.box().x(), b.position.x() + b.box().x());
  EXPECT_GE(c.position.x() - c.box().x(), b.position.x() - b.box().x() + b.wall - 1e-9);
}

TEST(KinematicBackend, ABoardIsSeenWithItsHandleAndTakenByIt) {
  World w("object board : cutting_board at (0.6, 0.1)");
  std::optional<Eigen::Vector3d> handle;
  for (const PerceivedObject& o : w.backend.perception().perceive())
    if (o.name == "board") handle = o.handle;
  ASSERT_TRUE(handle);  // 32 cm board, 10 cm handle out of its -x end, 2 cm thick on the table
  EXPECT_NEAR(handle->x(), 0.6 - 0.16 - 0.05, 1e-9);
  EXPECT_NEAR(handle->y(), 0.1, 1e-9);
  EXPECT_NEAR(handle->z(), 0.012, 1e-9);  // 2 mm over the table
  w.move_to({handle->x(), handle->y(), 0.2});
  w.move_to({handle->x(), handle->y(), 0.035});
  w.close_hand();
  EXPECT_EQ(w.backend.held(), "board");
}

TEST(KinematicBackend, TheArmStopsOnTopOfAnObjectAndFeelsTheContactAlongZ) {
  World w("object box1 : box at (0.5, 0.0)");
  w.move_to({0.5, 0.0, 0.2});
  EXPECT_NEAR(w.backend.arm().pose().position.z(), 0.2, 1e-9);
  EXPECT_EQ(w.backend.arm().external_force().z(), 0.0);
  w.move_to({0.5, 0.0, 0.08});  // 2 cm into the box's top
  EXPECT_NEAR(w.backend.arm().pose().position.z(), 0.10, 1e-9);
  EXPECT_NEAR(w.backend.arm().external_force().z(), KinematicBackend::kStiffness * 0.02, 1e-6);
}

TEST(KinematicBackend, AForceCommandPressesWithThatForce) {
  World w("object box1 : box at (0.5, 0.0)");
  w.move_to({0.5, 0.0, 0.10});
  w.backend.arm().command_force({0, 0, -4});
  w.backend.step(kDt);
  EXPECT_GT(w.backend.arm().external_force().z(), 4.0);  // eq. 2.14's feed-forward and P term at first
  for (int k = 0; k < 3000; ++k) w.backend.step(kDt);
  EXPECT_NEAR(w.backend.arm().external_force().z(), 4.0, 0.05);  // the integral brings it to F_des
}

TEST(KinematicBackend, AClosingHandGripsTheObjectBetweenItsFingersAndCarriesIt) {
  World w("object apple : red_apple at (0.5, 0.0)");
  w.move_to({0.5, 0.0, 0.2});
  w.move_to({0.5, 0.0, 0.04});
  w.close_hand();
  EXPECT_EQ(w.backend.held(), "apple");
  const auto pads = w.backend.hand().tactile();
  EXPECT_EQ(pads.size(), 6u);
  EXPECT_GT(pads[0], 0.5);
  w.move_to({0.4, 0.2, 0.25});
  EXPECT_NEAR(w.backend.body("apple")->position.x(), 0.4, 1e-3);
  EXPECT_GT(w.backend.perception().surface_distance("apple", "table"), 0.1);
  w.open_hand();
  EXPECT_EQ(w.backend.held(), "");
  EXPECT_NEAR(w.backend.body("apple")->position.z(), 0.04, 1e-9);  // it fell onto the table (in 0.2 s)
  EXPECT_EQ(w.backend.hand().tactile()[0], 0.0);
}

TEST(KinematicBackend, AnEmptyHandClosesToItsLimitWithoutContact) {
  World w("object apple : red_apple at (0.5, 0.0)");
  w.move_to({0.3, 0.3, 0.2});
  w.close_hand(3.0);
  EXPECT_EQ(w.backend.held(), "");
  EXPECT_NEAR(w.backend.hand().positions()[1], M_PI / 2, 1e-9);
  EXPECT_EQ(w.backend.hand().tactile()[0], 0.0);
}

TEST(KinematicBackend, AHeldObjectPlacedOnAnotherStopsOnItsTop) {
  World w("object apple : red_apple at (0.5, 0.0)\nobject box1 : box at (0.6, -0.2)");
  w.move_to({0.5, 0.0, 0.04});
  w.close_hand();
  w.move_to({0.5, 0.0, 0.3});
  w.move_to({0.6, -0.2, 0.3});
  w.move_to({0.6, -0.2, 0.1});  // would push the apple into the box
  EXPECT_NEAR(w.backend.body("apple")->bottom(), 0.10, 1e-9);
  EXPECT_GT(w.backend.arm().external_force().z(), 3.0);
  EXPECT_EQ(w.backend.perception().surface_distance("apple", "box1"), 0.0);
}

TEST(KinematicBackend, PressingOnTopAndMovingSidewaysDragsTheObjectUntilItMeetsAnother) {
  World w("object apple : red_apple at (0.5, 0.0)\nobject box1 : box at (0.5, 0.2)");
  w.move_to({0.5, 0.0, 0.079});  // pressing 1 mm into the apple's top
  w.move_to({0.5, 0.3, 0.079}, 2.0);
  const Body* apple = w.backend.body("apple");
  EXPECT_NEAR(apple->position.y(), 0.2 - 0.06 - 0.04, 1e-3);  // stopped at the box's side
  EXPECT_LT(w.backend.perception().surface_distance("apple", "box1"), 0.002);
}

TEST(KinematicBackend, VisionReportsPositionsWithSeededNoiseAndYawForElongatedObjects) {
  World a("object c : cucumber at (0.5, 0.0) yaw 30 deg\nobject o : orange at (0.4, 0.2)\nnoise = 2 mm");
  World b("object c : cucumber at (0.5, 0.0) yaw 30 deg\nobject o : orange at (0.4, 0.2)\nnoise = 2 mm");
  const auto pa = a.backend.perception().perceive();
  const auto pb = b.backend.perception().perceive();
  ASSERT_EQ(pa.size(), 3u);  // table, c, o
  EXPECT_EQ(pa[1].position, pb[1].position);  // same seed, same picture
  EXPECT_LT((pa[1].position - Eigen::Vector3d(0.5, 0.0, 0.02)).norm(), 0.01);
  EXPECT_NE(pa[1].position, Eigen::Vector3d(0.5, 0.0, 0.02));  // but noisy
  ASSERT_TRUE(pa[1].yaw);
  EXPECT_NEAR(*pa[1].yaw, M_PI / 6, 1e-9);
  EXPECT_FALSE(pa[2].yaw);  // a round fruit has no yaw
}

TEST(KinematicBackend, FaultsMoveRemoveAndSnatch) {
  World w("object apple : red_apple at (0.5, 0.0)\nobject box1 : box at (0.6, 0.3)");
  Call move{"move", {{"", Value{Symbol{"apple"}}}, {"by", Value{Vector{{{0.05, Dimension::length}, {0, Dimension::none}, {0, Dimension::none}}}}}}};
  w.backend.apply_fault(move);
  EXPECT_NEAR(w.backend.body("apple")->position.x(), 0.55, 1e-9);
  EXPECT_NEAR(w.backend.body("apple")->position.z(), 0.04, 1e-9);

  w.move_to({0.55, 0.0, 0.04});
  w.close_hand();
  ASSERT_EQ(w.backend.held(), "apple");
  w.move_to({0.55, 0.0, 0.3});
  w.backend.apply_fault(Call{"snatch", {}});
  EXPECT_EQ(w.backend.held(), "");
  EXPECT_NEAR(w.backend.body("apple")->position.z(), 0.04, 1e-9);  // set down on the table
  EXPECT_EQ(w.backend.hand().tactile()[0], 0.0);

  w.backend.apply_fault(Call{"remove", {{"", Value{Symbol{"box1"}}}}});
  EXPECT_EQ(w.backend.body("box1"), nullptr);
  EXPECT_THAT(w.backend.objects(), ::testing::ElementsAre("table", "apple"));
  EXPECT_THROW(w.backend.apply_fault(Call{"remove", {{"", Value{Symbol{"box1"}}}}}), std::invalid_argument);
}

}  // namespace
}  // namespace lam::kinematic
