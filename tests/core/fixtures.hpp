#pragma once
// Actions written out in C++ for the core tests, so they do not depend on the .act front end.

#include <string>
#include <vector>

#include "lam/core/action.hpp"
#include "lam/core/planner.hpp"

namespace lam::test {

inline std::vector<Rel> rels(const std::string& letters) {
  std::vector<Rel> out;
  for (char c : letters) {
    if (c != ' ') out.push_back(*rel_from_char(c));
  }
  return out;
}

inline SecRow row(Role a, Role b, const std::string& letters) { return {{a, b}, rels(letters)}; }

inline PrimitiveCall call(std::string name, std::string target = {}) {
  PrimitiveCall c{std::move(name), {}};
  if (!target.empty()) c.args.push_back({"target", Value{Symbol{std::move(target)}}});
  return c;
}

/// Put on top as thesis Figure 2.2 / Table 2.2 / Figure 2.13 define it.
inline ActionDef put_on_top() {
  using R = Role;
  ActionDef a;
  a.id = "put_on_top";
  a.title = "Put on top";
  a.category = {"without_main_support", "primary_is_secondary_support"};
  a.roles = {{R::manipulator, {}}, {R::main, {}}, {R::primary, {}}, {R::secondary, {}},
             {R::secondary_support, R::primary}};
  a.sec = SecMatrix({
      row(R::manipulator, R::main, "NTTTN"),
      row(R::manipulator, R::secondary, "*****"),
      row(R::manipulator, R::primary, "*****"),
      row(R::main, R::secondary, "NNNTT"),
      row(R::main, R::primary, "TTNNN"),
      row(R::primary, R::secondary, "TTTTT"),
      row(R::main, R::secondary_support, "TTNNN"),
  });
  a.steps = {{call("hand_preshape"), call("arm_move", "main"), call("hand_grasp")},
             {call("arm_move", "primary")},
             {call("arm_move", "secondary")},
             {call("hand_release"), call("arm_move", "secondary")}};
  a.rules = {{{R::manipulator, R::main}, {1, 3}},
             {{R::main, R::secondary}, {5}},
             {{R::main, R::primary}, {7}},
             {{R::primary, R::secondary}, {8, 9}},
             {{R::main, R::secondary_support}, {7}}};
  return a;
}

/// Take down as thesis Figure 2.3 and Table 2.4 define it (R8 absent, R7 = R4).
inline ActionDef take_down() {
  using R = Role;
  ActionDef a = put_on_top();
  a.id = "take_down";
  a.title = "Take down";
  a.category = {"without_main_support", "primary_support_is_secondary"};
  a.roles = {{R::manipulator, {}}, {R::main, {}}, {R::primary, {}}, {R::secondary, {}},
             {R::primary_support, R::secondary}};
  a.sec = SecMatrix({
      row(R::manipulator, R::main, "NTTTN"),
      row(R::manipulator, R::secondary, "*****"),
      row(R::manipulator, R::primary, "*****"),
      row(R::main, R::secondary, "NNNTT"),
      row(R::main, R::primary, "TTNNN"),
      row(R::primary, R::secondary, "TTTTT"),
      row(R::main, R::primary_support, "NNNTT"),
  });
  a.rules = {{{R::manipulator, R::main}, {1, 3}},
             {{R::main, R::secondary}, {5}},
             {{R::main, R::primary}, {7}},
             {{R::primary, R::secondary}, {8, 9}},
             {{R::main, R::primary_support}, {5}}};
  return a;
}

/// A tool action: cut as lam's library defines it.
inline ActionDef cut() {
  using R = Role;
  ActionDef a;
  a.id = "cut";
  a.category = {"with_main_support", "main_only"};
  a.roles = {{R::manipulator, {}}, {R::tool, {}}, {R::main, {}}, {R::main_support, {}}};
  a.sec = SecMatrix({
      row(R::manipulator, R::tool, "NTTTN"),
      row(R::tool, R::main, "NNTNN"),
      row(R::main, R::main_support, "TTTTT"),
  });
  a.steps = {{call("hand_grasp")}, {call("arm_move", "main")}, {call("arm_move_periodic")}, {call("hand_release")}};
  return a;
}

/// Thesis Figure 4.5: the red apple on the box, the green one on the table; the goal swaps them
/// (put on top and take down, the table never main).
inline PlanningProblem apples_and_box() {
  PlanningProblem p;
  p.actions = {planner_action(put_on_top()), planner_action(take_down())};
  p.objects = {"apple_green", "apple_red", "box", "table"};
  p.initial.set("apple_red", "box", true);
  p.initial.set("apple_green", "table", true);
  p.initial.set("box", "table", true);
  p.goal = {{true, "apple_green", "box"}, {false, "apple_red", "box"}, {true, "apple_red", "table"}, {false, "apple_green", "table"}};
  p.fixed = {"table"};
  return p;
}

}  // namespace lam::test
