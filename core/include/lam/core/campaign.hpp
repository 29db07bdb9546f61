#pragma once
// Campaigns (docs/campaigns.md; thesis Appendix B): cases — an action with object classes in
// its roles — each run as many trials, every trial a fresh scene with poses drawn in a region.
// Drawing is pure and seeded: the same campaign, case, trial and seed give the same scene.

#include <optional>
#include <random>
#include <string>
#include <vector>

#include "lam/core/object_class.hpp"
#include "lam/core/robot.hpp"
#include "lam/core/scene.hpp"
#include "lam/core/task.hpp"
#include "lam/core/value.hpp"

namespace lam {

/// Where a case's object starts: on the table at a drawn pose, or relative to another of the
/// case's objects (`main = cucumber on cutting_board`, `in bucket`, `beside box`).
struct CaseObject {
  enum class Placement { table, on, in, beside };
  std::string role;    ///< the role it is bound to; empty for an object only placed on (a board)
  std::string cls;
  Placement placement = Placement::table;
  int target = -1;     ///< index into CampaignCase::objects of what it is on, in or beside
};

struct CampaignCase {
  std::string action;               ///< the action's id
  std::vector<CaseObject> objects;  ///< bound and extra objects, targets before what they hold
  std::vector<std::string> table_roles;  ///< roles bound to the scene's table
  std::map<std::string, Value> params;   ///< parameters of the invocation, as written
  bool free_goal = false;           ///< `goal = free`: a free place in the region, drawn per trial
  std::optional<int> expected, of;  ///< `expect N of M`: a reference's successes
  std::string label;                ///< as written: "take_down(main = blue_cup on box, …)"
};

struct Campaign {
  std::string name;
  std::optional<std::string> robot;
  std::vector<double> robot_at;
  int trials = 3;            ///< per case
  unsigned seed = 1;
  /// Recoveries each trial's action may make (a scene's `retries`); none given: lamrun's default.
  /// 0 measures as thesis Appendix B did, "without error handling".
  std::optional<int> retries;
  double x_min = 0.35, x_max = 0.65, y_min = -0.3, y_max = 0.3;  ///< m, where poses are drawn
  double yaw_min = 0.0, yaw_max = 0.0;                           ///< rad
  std::vector<CampaignCase> cases;
};

/// One trial, drawn: the scene's objects and the invocation.
struct Trial {
  std::size_t case_index = 0;
  int trial = 1;       ///< 1-based
  unsigned seed = 1;   ///< the trial's own: its poses, and the simulation's noise
  Scene scene;         ///< the objects only (the table comes from the loader)
  Invocation invocation;
  std::optional<std::pair<double, double>> goal;  ///< the drawn free goal
};

/// Draws trial `trial` (1-based) of a case: every table object uniformly in the region with a
/// yaw in the range, none within 1 cm of another's footprint and each within the robot's
/// reach; stacked and side-by-side objects relative to their targets. Throws
/// std::invalid_argument with a sentence when no such poses are found in 10,000 draws.
Trial draw_trial(const Campaign& campaign, std::size_t case_index, int trial, const ClassLibrary& classes,
                 const RobotDecl& robot);

/// The trial as a .act file that imports `import_path` (the campaign's file): what each trial
/// process runs, and what a user reruns by hand.
std::string trial_act(const Trial& trial, const Campaign& campaign, const std::string& import_path,
                      const std::string& robot);

}  // namespace lam
