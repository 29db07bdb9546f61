#include "put_back.hpp"

namespace lam::tools {

namespace {

Value length_vector(double x, double y, double z) {
  return Value{Vector{{{x, Dimension::length}, {y, Dimension::length}, {z, Dimension::length}}}};
}

PrimitiveCall arm_move(const std::string& target, std::vector<Argument> more = {}) {
  PrimitiveCall c{"arm_move", {{"target", Value{Symbol{target}}}}};
  c.args.insert(c.args.end(), more.begin(), more.end());
  return c;
}

}  // namespace

ActionDef put_back_action() {
  ActionDef a;
  a.id = "put_back";
  a.title = "Put back";
  a.category = {"without_main_support"};
  a.roles = {{Role::manipulator, {}}, {Role::main, {}}, {Role::secondary, {}}};
  a.sec = SecMatrix({{{Role::manipulator, Role::main}, {Rel::T, Rel::T, Rel::N}},
                     {{Role::main, Role::secondary}, {Rel::N, Rel::T, Rel::T}}});
  // Straight up first, clear of what it was set on (not dragging it along), then as take down
  // sets its object down: above the place, and slowly down until it touches.
  a.steps = {{arm_move("main", {{"offset", length_vector(0, 0, 0.10)}}), arm_move("goal", {{"offset", length_vector(0, 0, 0.15)}}),
              arm_move("goal", {{"offset", length_vector(0, 0, -0.02)}, {"duration", Value{Quantity{3.0, Dimension::time}}}})},
             {PrimitiveCall{"hand_release", {}}, arm_move("free")}};
  a.rules = {{{Role::manipulator, Role::main}, {1, 3}}, {{Role::main, Role::secondary}, {5}}};
  return a;
}

}  // namespace lam::tools
