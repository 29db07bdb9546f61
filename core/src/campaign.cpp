#include "lam/core/campaign.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "lam/core/object_model.hpp"

namespace lam {

namespace {

constexpr double kClearance = 0.01;   // m between two objects' footprints on the table
constexpr double kReachMargin = 0.05;  // m inside the robot's reach
constexpr int kDraws = 10000;

/// A footprint: centre and radius of the circle around the object's box, its yaw whatever it is.
struct Footprint {
  double x, y, r;
  int object = -1;
  bool overlaps(const Footprint& o) const { return std::hypot(x - o.x, y - o.y) < r + o.r + kClearance; }
};

std::string object_name(const std::string& cls, std::map<std::string, int>& used) {
  return fmt::format("{}{}", cls, ++used[cls]);
}

}  // namespace

Trial draw_trial(const Campaign& campaign, std::size_t case_index, int trial, const ClassLibrary& classes,
                 const RobotDecl& robot) {
  const CampaignCase& c = campaign.cases.at(case_index);
  Trial out;
  out.case_index = case_index;
  out.trial = trial;
  // The trial's own seed, from the campaign's, the case and the trial: reruns draw the same.
  std::seed_seq seq{campaign.seed, static_cast<unsigned>(case_index), static_cast<unsigned>(trial)};
  std::mt19937 rng(seq);
  out.seed = std::uniform_int_distribution<unsigned>(1, 999999)(rng);
  std::uniform_real_distribution<double> ux(campaign.x_min, campaign.x_max), uy(campaign.y_min, campaign.y_max),
      uyaw(campaign.yaw_min, campaign.yaw_max);
  const Eigen::Vector3d base = robot.base() + (campaign.robot_at.size() >= 2
                                                   ? Eigen::Vector3d(campaign.robot_at[0], campaign.robot_at[1], 0.0)
                                                   : Eigen::Vector3d::Zero());
  const double reach = robot.reach() - kReachMargin;
  auto reachable = [&](double x, double y) { return std::hypot(x - base.x(), y - base.y()) <= reach; };

  std::vector<Eigen::Vector3d> half(c.objects.size()), centre(c.objects.size(), Eigen::Vector3d::Zero());
  for (std::size_t k = 0; k < c.objects.size(); ++k) {
    const std::optional<ObjectShape> shape = class_shape(c.objects[k].cls, classes);
    if (!shape) throw std::invalid_argument(fmt::format("class {} has no shape to draw", c.objects[k].cls));
    half[k] = shape->bounds_half_extents();
    centre[k] = shape->bounds_centre();
  }
  // Whole draws until every object fits: objects on the table, then what stands beside them.
  std::map<std::string, int> used;
  std::vector<std::string> names;
  for (const CaseObject& o : c.objects) names.push_back(object_name(o.cls, used));
  for (int attempt = 0; attempt < kDraws; ++attempt) {
    std::vector<Footprint> placed;
    std::vector<std::pair<double, double>> at(c.objects.size());
    std::vector<double> yaw(c.objects.size(), 0.0);
    bool ok = true;
    for (std::size_t k = 0; k < c.objects.size() && ok; ++k) {
      const CaseObject& o = c.objects[k];
      const double r = std::hypot(half[k].x(), half[k].y());
      if (o.placement == CaseObject::Placement::table) {
        at[k] = {ux(rng), uy(rng)};
        yaw[k] = uyaw(rng);
      } else if (o.placement == CaseObject::Placement::beside) {
        // Touching one of the target's four sides, drawn, turned as the target is: the boxes
        // around both meet face to face (a ball's box touches where the ball does).
        const std::size_t t = static_cast<std::size_t>(o.target);
        const int side = std::uniform_int_distribution<int>(0, 3)(rng);
        const int axis = side % 2;  // 0: the target's x, 1: its y
        const double d = (half[t][axis] + half[k][axis]) * (side < 2 ? 1.0 : -1.0);
        const double a = yaw[t] + (axis == 1 ? M_PI / 2 : 0.0);
        at[k] = {at[t].first + d * std::cos(a), at[t].second + d * std::sin(a)};
        yaw[k] = yaw[t];
        // It stands in the region too: the region is where the case's objects are.
        ok = at[k].first >= campaign.x_min && at[k].first <= campaign.x_max && at[k].second >= campaign.y_min &&
             at[k].second <= campaign.y_max;
      } else {  // on or in its target: the loader rests it on (or in) what is below
        at[k] = at[static_cast<std::size_t>(o.target)];
        yaw[k] = uyaw(rng);
        continue;
      }
      // The circle goes round the object's box, which a handle moves off the object's position.
      const double cx = centre[k].x() * std::cos(yaw[k]), cy = centre[k].x() * std::sin(yaw[k]);
      Footprint f{at[k].first + cx, at[k].second + cy, r, static_cast<int>(k)};
      if (!reachable(f.x, f.y)) ok = false;
      for (std::size_t j = 0; j < placed.size() && ok; ++j) {
        // The side-by-side pair touches on purpose; everything else keeps its distance.
        if (o.placement == CaseObject::Placement::beside && placed[j].object == o.target) continue;
        if (f.overlaps(placed[j])) ok = false;
      }
      placed.push_back(f);
    }
    std::optional<std::pair<double, double>> goal;
    if (ok && c.free_goal) {
      // A free place for the first bound object: clear of everything, reachable.
      const double r = c.objects.empty() ? 0.03 : std::hypot(half[0].x(), half[0].y());
      for (int g = 0; g < 100 && !goal; ++g) {
        const Footprint f{ux(rng), uy(rng), r};
        bool free = reachable(f.x, f.y);
        for (const Footprint& p : placed) free = free && !f.overlaps(p);
        if (free) goal = std::pair{f.x, f.y};
      }
      ok = goal.has_value();
    }
    if (!ok) continue;
    for (std::size_t k = 0; k < c.objects.size(); ++k) {
      SceneObject so{names[k], c.objects[k].cls, {at[k].first, at[k].second}, yaw[k], {}};
      out.scene.objects.push_back(std::move(so));
    }
    out.invocation.action = c.action;
    for (std::size_t k = 0; k < c.objects.size(); ++k)
      if (!c.objects[k].role.empty()) out.invocation.roles[*role_from_name(c.objects[k].role)] = names[k];
    for (const std::string& r : c.table_roles) out.invocation.roles[*role_from_name(r)] = "table";
    out.invocation.params = c.params;
    out.goal = goal;
    return out;
  }
  throw std::invalid_argument(fmt::format("case {}: no poses for its objects fit the region ({} draws); widen x and y",
                                          c.label, kDraws));
}

std::string trial_act(const Trial& trial, const Campaign& campaign, const std::string& import_path,
                      const std::string& robot) {
  const CampaignCase& c = campaign.cases.at(trial.case_index);
  std::string out = fmt::format("# lamrun bench: campaign {}, case {} ({}), trial {} of {}\n", campaign.name,
                                trial.case_index + 1, c.label, trial.trial, campaign.trials);
  out += fmt::format("import \"{}\"\n", import_path);
  out += fmt::format("scene trial {{ robot {}", robot);
  if (campaign.robot_at.size() >= 2)
    out += fmt::format(" at ({:.4f}, {:.4f}{})", campaign.robot_at[0], campaign.robot_at[1],
                       campaign.robot_at.size() > 2 ? fmt::format(", {:.4f}", campaign.robot_at[2]) : "");
  out += fmt::format("; seed = {}", trial.seed);
  if (campaign.retries) out += fmt::format("; retries = {}", *campaign.retries);
  out += "\n";
  for (const SceneObject& o : trial.scene.objects)
    out += fmt::format("  object {} : {} at ({:.4f}, {:.4f}) yaw {:.2f} deg\n", o.name, o.cls, o.at[0], o.at[1],
                       o.yaw.value_or(0.0) * 180.0 / M_PI);
  out += "}\n";
  std::vector<std::string> args;
  for (const auto& [role, object] : trial.invocation.roles) args.push_back(fmt::format("{} = {}", role_name(role), object));
  for (const auto& [name, value] : trial.invocation.params) args.push_back(fmt::format("{} = {}", name, to_string(value)));
  if (trial.goal) args.push_back(fmt::format("goal = ({:.4f}, {:.4f})", trial.goal->first, trial.goal->second));
  out += fmt::format("task trial in trial {{ {}({}) }}\n", c.action, fmt::join(args, ", "));
  return out;
}

}  // namespace lam
