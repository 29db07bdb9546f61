// Campaigns (docs/campaigns.md): a campaign block lowered to cases, and trials drawn from it —
// the same seed gives the same scene, objects on the table keep apart and within reach, stacked
// and side-by-side objects are where their placement says, over many draws across the region.

#include <gtest/gtest.h>

#include <cmath>

#include "lam/core/campaign.hpp"
#include "lam/core/object_model.hpp"
#include "lam/core/scene_checks.hpp"
#include "lam/core/task_runner.hpp"
#include "lam/dsl/load.hpp"

namespace lam::dsl {
namespace {

constexpr std::string_view kCampaign = R"(
import "std.act"
campaign checks {
  robot lwr_sdh
  trials = 4
  seed = 11
  x = (35 cm, 70 cm)
  y = (-30 cm, 30 cm)
  yaw = (-45 deg, 45 deg)
  case take_down(main = blue_cup on box, primary = box, secondary = table, goal = free) expect 3 of 3
  case push_apart(main = green_apple beside box, primary = box)
  case cut(tool = yellow_knife, main = cucumber on cutting_board)
  case put_on_top(main = cucumber, primary = table, secondary = gray_board)
}
)";

struct Loaded {
  LoadResult result;
  const Campaign& campaign() const { return result.program.campaigns.at(0); }
  const RobotDecl& robot() const { return result.program.robots.at("lwr_sdh"); }
};

Loaded load() {
  LoadOptions options;
  options.act_path = {"actions", "robots"};
  Loaded l{load_source(kCampaign, "campaign.act", options)};
  for (const Diagnostic& d : l.result.diagnostics) ADD_FAILURE() << format(d);
  return l;
}

TEST(Campaign, BlockLowersToCasesWithPlacementsAndExpectations) {
  const Loaded l = load();
  const Campaign& c = l.campaign();
  EXPECT_EQ(c.trials, 4);
  EXPECT_EQ(c.seed, 11u);
  EXPECT_DOUBLE_EQ(c.x_min, 0.35);
  EXPECT_NEAR(c.yaw_max, M_PI / 4, 1e-12);
  ASSERT_EQ(c.cases.size(), 4u);
  const CampaignCase& take = c.cases[0];
  ASSERT_EQ(take.objects.size(), 2u);  // the box first: what the cup stands on
  EXPECT_EQ(take.objects[0].cls, "box");
  EXPECT_EQ(take.objects[1].placement, CaseObject::Placement::on);
  EXPECT_EQ(take.objects[1].target, 0);
  EXPECT_TRUE(take.free_goal);
  EXPECT_EQ(take.expected, 3);
  // A placement on a class no role is bound to brings an object of its own.
  const CampaignCase& cut = c.cases[2];
  ASSERT_EQ(cut.objects.size(), 3u);
  EXPECT_TRUE(std::any_of(cut.objects.begin(), cut.objects.end(),
                          [](const CaseObject& o) { return o.cls == "cutting_board" && o.role.empty(); }));
}

TEST(Campaign, TheSameSeedDrawsTheSameTrialAndAnotherTrialDiffers) {
  const Loaded l = load();
  const ClassLibrary& classes = l.result.program.classes;
  const Trial a = draw_trial(l.campaign(), 3, 2, classes, l.robot());
  const Trial b = draw_trial(l.campaign(), 3, 2, classes, l.robot());
  const Trial other = draw_trial(l.campaign(), 3, 3, classes, l.robot());
  EXPECT_EQ(trial_act(a, l.campaign(), "x.act", "lwr_sdh"), trial_act(b, l.campaign(), "x.act", "lwr_sdh"));
  EXPECT_NE(trial_act(a, l.campaign(), "x.act", "lwr_sdh"), trial_act(other, l.campaign(), "x.act", "lwr_sdh"));
  EXPECT_NE(a.seed, other.seed);
}

TEST(Campaign, DrawnPosesKeepApartStayInReachAndFollowTheirPlacements) {
  const Loaded l = load();
  const Campaign& c = l.campaign();
  const ClassLibrary& classes = l.result.program.classes;
  const double reach = l.robot().reach();
  for (std::size_t k = 0; k < c.cases.size(); ++k) {
    for (int t = 1; t <= 200; ++t) {
      const Trial trial = draw_trial(c, k, t, classes, l.robot());
      const auto& objects = trial.scene.objects;
      const CampaignCase& cs = c.cases[k];
      ASSERT_EQ(objects.size(), cs.objects.size());
      for (std::size_t i = 0; i < objects.size(); ++i) {
        const auto& p = objects[i].at;
        EXPECT_LE(std::hypot(p[0], p[1]), reach) << objects[i].name;
        EXPECT_GE(*objects[i].yaw, c.yaw_min - 1e-12);
        EXPECT_LE(*objects[i].yaw, c.yaw_max + 1e-12);
        const CaseObject& o = cs.objects[i];
        const Eigen::Vector3d hi = class_shape(o.cls, classes)->bounds_half_extents();
        if (o.placement == CaseObject::Placement::table || o.placement == CaseObject::Placement::beside) {
          // In the region, what stands beside another too (a banana end to end with a cucumber
          // drawn near the region's edge would lie 20 cm from the robot's base).
          EXPECT_GE(p[0], c.x_min) << objects[i].name;
          EXPECT_LE(p[0], c.x_max) << objects[i].name;
          EXPECT_GE(p[1], c.y_min) << objects[i].name;
          EXPECT_LE(p[1], c.y_max) << objects[i].name;
        }
        if (o.placement == CaseObject::Placement::on || o.placement == CaseObject::Placement::in) {
          EXPECT_EQ(p, objects[o.target].at) << "stacked on its target";
        } else if (o.placement == CaseObject::Placement::beside) {
          // Beside: face to face with its target along one of the target's axes.
          const Eigen::Vector3d ht = class_shape(cs.objects[o.target].cls, classes)->bounds_half_extents();
          const double d = std::hypot(p[0] - objects[o.target].at[0], p[1] - objects[o.target].at[1]);
          EXPECT_TRUE(std::abs(d - (hi.x() + ht.x())) < 1e-9 || std::abs(d - (hi.y() + ht.y())) < 1e-9) << d;
        }
        // Objects on the table that are not placed together keep 1 cm between their footprints:
        // the circles round their boxes, handles included (a spoon's handle reaches 14.5 cm
        // from its head).
        auto middle = [&](std::size_t n) {
          const Eigen::Vector3d off = class_shape(cs.objects[n].cls, classes)->bounds_centre();
          const double yaw = *objects[n].yaw;
          return Eigen::Vector2d(objects[n].at[0] + off.x() * std::cos(yaw), objects[n].at[1] + off.x() * std::sin(yaw));
        };
        for (std::size_t j = 0; j < i; ++j) {
          if (o.placement != CaseObject::Placement::table || cs.objects[j].placement != CaseObject::Placement::table) continue;
          const Eigen::Vector3d hj = class_shape(cs.objects[j].cls, classes)->bounds_half_extents();
          const double d = (middle(i) - middle(j)).norm();
          EXPECT_GE(d, std::hypot(hi.x(), hi.y()) + std::hypot(hj.x(), hj.y()) + 0.01 - 1e-9);
        }
      }
      if (cs.free_goal) {
        ASSERT_TRUE(trial.goal.has_value());
        EXPECT_LE(std::hypot(trial.goal->first, trial.goal->second), reach);
      }
    }
  }
}

// Every trial the shipped campaigns draw passes the scene checks a run makes before it moves
// (docs/dsl.md): nothing off the table, nothing resting on another's edge.
TEST(Campaign, ShippedCampaignsDrawScenesThatPassTheSceneChecks) {
  LoadOptions options;
  options.act_path = {"actions", "robots"};
  const LoadResult r = load_files({"examples/campaigns/appendix_b.act", "examples/campaigns/table_2_6.act"}, options);
  ASSERT_TRUE(r.ok());
  const RobotDecl& robot = r.program.robots.at("lwr_sdh");
  int drawn = 0;
  for (const Campaign& c : r.program.campaigns) {
    for (std::size_t k = 0; k < c.cases.size(); ++k) {
      for (int t = 1; t <= 20; ++t) {
        Trial trial = draw_trial(c, k, t, r.program.classes, robot);
        trial.scene.objects.push_back({"table", "kitchen_table", {0.5, 0.0, -0.02}, std::nullopt, {}});
        for (const PlacementProblem& p : check_placements(trial.scene, r.program.classes))
          ADD_FAILURE() << c.name << " case " << k + 1 << " trial " << t << ": " << p.message;
        ++drawn;
      }
    }
  }
  EXPECT_GE(drawn, 2000);
}

TEST(Campaign, RetriesReachEachTrialsSceneAsItsErrorHandlingBound) {
  LoadOptions options;
  options.act_path = {"actions", "robots"};
  const LoadResult r = load_source(R"(
import "std.act"
campaign plain { robot lwr_sdh; retries = 0
  case poke(main = red_apple) }
)", "plain.act", options);
  ASSERT_TRUE(r.ok());
  const Campaign& c = r.program.campaigns.at(0);
  ASSERT_TRUE(c.retries);
  EXPECT_EQ(*c.retries, 0);
  const Trial trial = draw_trial(c, 0, 1, r.program.classes, r.program.robots.at("lwr_sdh"));
  // The trial file, with the campaign's import swapped for the library, lowers to a scene that has it.
  std::string act = trial_act(trial, c, "plain.act", "lwr_sdh");
  act.replace(act.find("import \"plain.act\""), 18, "import \"std.act\"");
  const LoadResult t = load_source(act, "trial.act", options);
  for (const Diagnostic& d : t.diagnostics) ADD_FAILURE() << format(d);
  const auto& properties = t.program.scenes.at("trial").properties;
  const auto retries = properties.find("retries");
  ASSERT_NE(retries, properties.end());
  ASSERT_TRUE(retries->second.quantity());
  EXPECT_EQ(retries->second.quantity()->value, 0.0);
  // A run takes it over the robot's `retries` (3 for lwr_sdh); a scene without one, the robot's.
  RunSettings settings;
  settings.engine.max_retries = 7;
  const RobotDecl& robot = t.program.robots.at("lwr_sdh");
  apply_declared_settings(robot, t.program.scenes.at("trial"), settings);
  EXPECT_EQ(settings.engine.max_retries, 0);
  apply_declared_settings(robot, Scene{}, settings);
  EXPECT_EQ(settings.engine.max_retries, 3);
}

TEST(Campaign, ARegionTooSmallForTheObjectsIsRefusedWithASentence) {
  LoadOptions options;
  options.act_path = {"actions", "robots"};
  const LoadResult r = load_source(R"(
import "std.act"
campaign tight { robot lwr_sdh; x = (50 cm, 51 cm); y = (0 cm, 1 cm)
  case push_together(main = green_apple, secondary = box) }
)", "tight.act", options);
  ASSERT_TRUE(r.ok());
  try {
    draw_trial(r.program.campaigns.at(0), 0, 1, r.program.classes, r.program.robots.at("lwr_sdh"));
    FAIL() << "no poses fit, yet a trial was drawn";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("no poses for its objects fit the region"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace lam::dsl
