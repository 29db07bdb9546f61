// Lowering campaigns (docs/campaigns.md): the region drawn from, the settings, and each case's
// roles as classes with their placements.

#include "lowerer.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

#include <fmt/ranges.h>

#include "lam/core/did_you_mean.hpp"

namespace lam::dsl::lowering {

std::optional<std::pair<double, double>> Lowerer::range(ErrorHandler& h, const ast::Property& p, Dimension dimension) {
  bool ok = true;
  const Value v = ValueLowering{h, ok}(p.value);
  if (!ok) return std::nullopt;
  const Vector* r = v.vector();
  if (!r || r->elements.size() != 2 || !dimension_fits(dimension, r->elements[0].dimension) ||
      !dimension_fits(dimension, r->elements[1].dimension)) {
    h.error(h.where(p.value), fmt::format("{} is a range ({}, {}) of {}", p.name.name,
                                          dimension == Dimension::angle ? "low angle" : "low", dimension == Dimension::angle ? "high angle" : "high",
                                          dimension == Dimension::angle ? "angles" : "lengths"));
    return std::nullopt;
  }
  if (r->elements[0].value > r->elements[1].value) {
    h.error(h.where(p.value), fmt::format("{} runs from low to high; here the low end is above the high one", p.name.name));
    return std::nullopt;
  }
  return std::pair{r->elements[0].value, r->elements[1].value};
}

void Lowerer::add_campaign(ErrorHandler& h, const ast::Campaign& c) {
  if (defined_twice(campaigns_seen_, h, c.name, "campaign")) return;
  Campaign campaign;
  campaign.name = c.name.name;
  for (const ast::CampaignItem& item : c.items) {
    if (const auto* r = boost::get<ast::SceneRobot>(&item.get())) {
      robot_line(h, *r, "a campaign", campaign.robot, campaign.robot_at);
    } else if (const auto* k = boost::get<ast::Case>(&item.get())) {
      if (auto lowered = case_of(h, *k)) campaign.cases.push_back(std::move(*lowered));
    } else {
      const auto& p = boost::get<ast::Property>(item.get());
      const std::string& name = p.name.name;
      if (name == "x" || name == "y" || name == "yaw") {
        auto r = range(h, p, name == "yaw" ? Dimension::angle : Dimension::length);
        if (!r) continue;
        if (name == "x") std::tie(campaign.x_min, campaign.x_max) = *r;
        else if (name == "y") std::tie(campaign.y_min, campaign.y_max) = *r;
        else std::tie(campaign.yaw_min, campaign.yaw_max) = *r;
      } else if (name == "trials" || name == "seed" || name == "retries") {
        const ast::Number* n = boost::get<ast::Number>(&p.value.get());
        if (!n) {
          h.error(h.where(p.value), fmt::format("{} is a whole number", name));
          continue;
        }
        auto w = whole(h, *n, name.c_str(), name == "trials" ? 1 : 0);
        if (!w) continue;
        if (name == "trials") campaign.trials = *w;
        else if (name == "retries") campaign.retries = *w;
        else campaign.seed = static_cast<unsigned>(*w);
      } else {
        h.error(h.where(p.name), fmt::format("a campaign has no setting '{}'{}", name,
                                             did_you_mean(name, std::vector<std::string>{"x", "y", "yaw", "trials", "seed", "retries"})));
      }
    }
  }
  p_.campaigns.push_back(std::move(campaign));
}

std::optional<CampaignCase> Lowerer::case_of(ErrorHandler& h, const ast::Case& k) {
  const ActionDef* action = action_named(h, k.action);
  if (!action) return std::nullopt;
  CampaignCase out;
  out.action = action->id;
  const std::size_t errors_before = h.errors();
  std::vector<std::string> labels;
  // Roles to classes first; then the placements, which may name them.
  std::map<std::string, int> role_object;
  std::vector<const ast::CaseBinding*> placed;
  std::set<Role> bound;
  for (const ast::CaseBinding& b : k.bindings) {
    const std::string& name = b.name.name;
    bool ok = true;
    Value v = ValueLowering{h, ok}(b.value);
    if (!ok) continue;
    labels.push_back(name + " = " + to_string(v) + (b.placement ? " " + b.placement->how.name + " " + b.placement->target.name : ""));
    if (name == "manipulator") {
      h.error(h.where(b.name), "the manipulator is the robot's hand and is never bound");
      continue;
    }
    if (auto r = role_from_name(name); r && action->has_role(*r)) {
      const Symbol* cls = v.symbol();
      if (!cls) {
        bound.insert(*r);  // reported here, not again as missing
        h.error(h.where(b.value), fmt::format("in a case, role '{}' is bound to an object class, not to {}", name, kind_name(v)));
        continue;
      }
      if (!bound.insert(*r).second) {
        h.error(h.where(b.name), fmt::format("role '{}' is bound twice", name));
        continue;
      }
      if (cls->name == "table") {
        if (b.placement) h.error(h.where(b.placement->how), "the table stays where it is; place the other objects on it");
        out.table_roles.push_back(name);
        continue;
      }
      if (!p_.classes.find(cls->name)) {
        if (!broken_classes_.count(cls->name))
          h.error(h.where(b.value), fmt::format("unknown class '{}'{}", cls->name, did_you_mean(cls->name, p_.classes.names())));
        continue;
      }
      if (!buildable(h, h.where(b.value), SceneObject{cls->name + "1", cls->name, {}, std::nullopt, {}})) continue;
      role_object[name] = static_cast<int>(out.objects.size());
      out.objects.push_back({name, cls->name, CaseObject::Placement::table, -1});
      if (b.placement) placed.push_back(&b);
      continue;
    }
    if (b.placement) {
      h.error(h.where(b.placement->how), fmt::format("only a role bound to a class is placed; '{}' is not a role of {}", name, action->id));
      continue;
    }
    if (name == "goal" && uses_goal(*action)) {
      if (const Symbol* s = v.symbol(); s && s->name == "free") {
        out.free_goal = true;
        continue;
      }
      const Vector* g = v.vector();
      if (!g || (g->elements.size() != 2 && g->elements.size() != 3)) {
        h.error(h.where(b.value), "goal is `free` (a free place drawn per trial) or a place (x, y)");
        continue;
      }
      out.params.insert_or_assign(name, std::move(v));
      continue;
    }
    bind_parameter(h, b.name, b.value, *action, std::move(v), out.params);
  }
  for (const ast::CaseBinding* b : placed) {
    CaseObject& o = out.objects[role_object.at(b->name.name)];
    const std::string& how = b->placement->how.name;
    o.placement = how == "on" ? CaseObject::Placement::on : how == "in" ? CaseObject::Placement::in : CaseObject::Placement::beside;
    const std::string& target = b->placement->target.name;
    if (target == b->name.name) {
      h.error(h.where(b->placement->target), fmt::format("'{}' cannot be placed {} itself", target, how));
      continue;
    }
    // A role by name, or the one role bound to that class, or else an object of its own.
    int same_class = -1, count = 0;
    for (const auto& [r, i] : role_object)
      if (out.objects[i].cls == target && r != b->name.name) {
        same_class = i;
        ++count;
      }
    if (auto it = role_object.find(target); it != role_object.end()) {
      o.target = it->second;
    } else if (count == 1) {
      o.target = same_class;
    } else if (count > 1) {
      h.error(h.where(b->placement->target), fmt::format("more than one role is bound to a {}; name the role it goes {}", target, how));
    } else if (std::find(out.table_roles.begin(), out.table_roles.end(), target) != out.table_roles.end() || target == "table") {
      o.placement = CaseObject::Placement::table;  // on the table is where every object starts
    } else if (p_.classes.find(target)) {
      o.target = static_cast<int>(out.objects.size());
      out.objects.push_back({"", target, CaseObject::Placement::table, -1});
    } else {
      std::vector<std::string> options = p_.classes.names();
      for (const auto& [r, i] : role_object) options.push_back(r);
      h.error(h.where(b->placement->target), fmt::format("'{}' is neither a role of this case nor a class{}", target, did_you_mean(target, options)));
    }
  }
  // Placements form no loop, and targets come before what they hold.
  for (std::size_t i = 0; i < out.objects.size(); ++i) {
    std::set<int> seen;
    for (int t = out.objects[i].target; t >= 0; t = out.objects[t].target) {
      if (!seen.insert(t).second || t == static_cast<int>(i)) {
        h.error(h.where(k.action), "the case's placements go round in a circle");
        return std::nullopt;
      }
    }
  }
  std::vector<CaseObject> ordered;
  std::vector<int> index(out.objects.size(), -1);
  std::function<void(int)> visit = [&](int i) {
    if (index[i] >= 0) return;
    if (out.objects[i].target >= 0) visit(out.objects[i].target);
    index[i] = static_cast<int>(ordered.size());
    ordered.push_back(out.objects[i]);
  };
  for (std::size_t i = 0; i < out.objects.size(); ++i) visit(static_cast<int>(i));
  for (CaseObject& o : ordered)
    if (o.target >= 0) o.target = index[o.target];
  out.objects = std::move(ordered);
  // Every role but the supports (inferred from the scene) and the same-object ones is bound.
  std::vector<std::string> missing;
  for (const RoleDecl& d : action->roles) {
    if (d.role == Role::manipulator || is_support(d.role) || d.same_as || bound.count(d.role)) continue;
    missing.emplace_back(role_name(d.role));
  }
  if (!missing.empty())
    h.error(h.where(k.action), fmt::format("{} needs {} bound: {}", action->id, missing.size() == 1 ? "the role" : "the roles",
                                           fmt::join(missing, ", ")));
  if (k.expect) {
    auto n = whole(h, k.expect->successes, "expect N of M: N", 0);
    auto m = whole(h, k.expect->trials, "expect N of M: M", 1);
    if (n && m && *n > *m) h.error(h.where(k.expect->successes), fmt::format("expect {} of {}: more successes than trials", *n, *m));
    out.expected = n;
    out.of = m;
  }
  out.label = fmt::format("{}({})", action->id, fmt::join(labels, ", "));
  if (h.errors() != errors_before) return std::nullopt;
  return out;
}

}  // namespace lam::dsl::lowering
