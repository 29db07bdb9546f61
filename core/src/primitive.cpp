#include "lam/core/primitive.hpp"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

#include "lam/core/did_you_mean.hpp"

namespace lam {

namespace {

Value vec(double x, double y, double z, Dimension d) {
  return Value{Vector{{{x, d}, {y, d}, {z, d}}}};
}
Value qty(double v, Dimension d) { return Value{Quantity{v, d}}; }
Value sym(std::string name) { return Value{Symbol{std::move(name)}}; }

ParamSpec required(std::string name, ParamKind kind, Dimension d, std::string doc) {
  ParamSpec p = make_param(std::move(name), kind, d, std::move(doc));
  p.required = true;
  return p;
}
ParamSpec optional(std::string name, ParamKind kind, Dimension d, std::optional<Value> def,
                   std::string doc) {
  ParamSpec p = make_param(std::move(name), kind, d, std::move(doc));
  p.default_value = std::move(def);
  return p;
}
ParamSpec choice(std::string name, std::vector<std::string> choices, std::string def,
                 std::string doc) {
  ParamSpec p = make_param(std::move(name), ParamKind::symbol, Dimension::none, std::move(doc));
  p.choices = std::move(choices);
  p.default_value = sym(std::move(def));
  return p;
}
ParamSpec role(std::string name, std::vector<std::string> extra, bool is_required,
               std::string doc) {
  ParamSpec p = make_param(std::move(name), ParamKind::role, Dimension::none, std::move(doc));
  p.choices = std::move(extra);
  p.required = is_required;
  return p;
}

/// A form as it is written: line(ROLE, ROLE).
std::string form_text(const RoleForm& form) {
  std::vector<std::string> args(form.roles, "ROLE");
  return fmt::format("{}({})", form.name, fmt::join(args, ", "));
}

std::string check_form(const ParamSpec& spec, const Call& c, const std::vector<std::string>& roles) {
  const auto form = std::find_if(spec.forms.begin(), spec.forms.end(), [&](const RoleForm& f) { return f.name == c.name; });
  if (form == spec.forms.end()) {
    std::vector<std::string> texts, names;
    for (const RoleForm& f : spec.forms) {
      texts.push_back(form_text(f));
      names.push_back(f.name);
    }
    std::vector<std::string> plain = spec.choices;
    if (plain.empty()) plain.push_back(spec.kind == ParamKind::frame ? "a frame" : "a role");
    return fmt::format("'{}' must be {} or {}, not '{}(…)'{}", spec.name, fmt::join(plain, ", "), fmt::join(texts, " or "),
                       c.name, did_you_mean(c.name, names));
  }
  if (c.args.size() != form->roles)
    return fmt::format("{} names {} role{}, not {}", form_text(*form), form->roles, form->roles == 1 ? "" : "s",
                       c.args.size());
  std::vector<std::string> accepted = roles;
  accepted.insert(accepted.end(), form->also.begin(), form->also.end());
  for (const Argument& a : c.args) {
    if (!a.name.empty()) return fmt::format("{} takes its roles in order, without names ('{} = …')", form_text(*form), a.name);
    if (!a.value.symbol()) return fmt::format("{} takes roles, not {}", form_text(*form), kind_name(a.value));
    const std::string& name = a.value.symbol()->name;
    if (std::find(accepted.begin(), accepted.end(), name) == accepted.end())
      return fmt::format("'{}' in {}(…) is not a role of this action{}{}", name, form->name,
                         form->also.empty() ? "" : fmt::format(" nor {}", fmt::join(form->also, ", ")),
                         did_you_mean(name, accepted));
  }
  return {};
}

}  // namespace

std::string check_value(const ParamSpec& spec, const Value& v,
                          const std::vector<std::string>& roles) {
  if (const Call* c = v.call(); c && !spec.forms.empty()) return check_form(spec, *c, roles);
  auto dimension_problem = [&](Dimension given) -> std::string {
    if (dimension_fits(spec.dimension, given)) return {};
    return fmt::format("'{}' must be {}, not {}", spec.name, dimension_name(spec.dimension),
                       dimension_name(given));
  };
  switch (spec.kind) {
    case ParamKind::quantity:
      if (!v.quantity()) return fmt::format("'{}' must be a number, not {}", spec.name, kind_name(v));
      return dimension_problem(v.quantity()->dimension);
    case ParamKind::vector: {
      if (!v.vector()) return fmt::format("'{}' must be a vector, not {}", spec.name, kind_name(v));
      if (spec.size > 0 && v.vector()->elements.size() != spec.size)
        return fmt::format("'{}' must have {} elements, not {}", spec.name, spec.size,
                           v.vector()->elements.size());
      for (const Quantity& q : v.vector()->elements) {
        if (auto p = dimension_problem(q.dimension); !p.empty()) return p;
      }
      return {};
    }
    case ParamKind::symbol:
      if (!v.symbol()) return fmt::format("'{}' must be a name, not {}", spec.name, kind_name(v));
      if (!spec.choices.empty() &&
          std::find(spec.choices.begin(), spec.choices.end(), v.symbol()->name) == spec.choices.end())
        return fmt::format("'{}' must be one of {}, not '{}'{}", spec.name,
                           fmt::join(spec.choices, ", "), v.symbol()->name,
                           did_you_mean(v.symbol()->name, spec.choices));
      return {};
    case ParamKind::role: {
      if (!v.symbol()) return fmt::format("'{}' must be a role, not {}", spec.name, kind_name(v));
      std::vector<std::string> accepted = roles;
      accepted.insert(accepted.end(), spec.choices.begin(), spec.choices.end());
      if (std::find(accepted.begin(), accepted.end(), v.symbol()->name) == accepted.end())
        return fmt::format("'{}' is not a role of this action nor one of {}{}", v.symbol()->name,
                           fmt::join(spec.choices, ", "), did_you_mean(v.symbol()->name, accepted));
      return {};
    }
    case ParamKind::frame:
      if (!v.symbol()) return fmt::format("'{}' must be a frame, not {}", spec.name, kind_name(v));
      return {};
    case ParamKind::grasp_type:
      if (!v.symbol()) return fmt::format("'{}' must be a grasp type, not {}", spec.name, kind_name(v));
      return {};
    case ParamKind::text:
      if (!v.text()) return fmt::format("'{}' must be a string, not {}", spec.name, kind_name(v));
      return {};
    case ParamKind::call:
      if (!v.call()) return fmt::format("'{}' must be a call such as name(…), not {}", spec.name, kind_name(v));
      if (!spec.choices.empty() &&
          std::find(spec.choices.begin(), spec.choices.end(), v.call()->name) == spec.choices.end())
        return fmt::format("'{}' must be one of {}, not '{}'{}", spec.name,
                           fmt::join(spec.choices, ", "), v.call()->name,
                           did_you_mean(v.call()->name, spec.choices));
      return {};
  }
  return {};
}

ParamSpec make_param(std::string name, ParamKind kind, Dimension dimension, std::string doc) {
  ParamSpec p;
  p.name = std::move(name);
  p.kind = kind;
  p.dimension = dimension;
  p.doc = std::move(doc);
  return p;
}

const ParamSpec* PrimitiveSignature::param(std::string_view param_name) const {
  for (const ParamSpec& p : params) {
    if (p.name == param_name) return &p;
  }
  return nullptr;
}

PrimitiveCatalog PrimitiveCatalog::standard() {
  using D = Dimension;
  using K = ParamKind;
  PrimitiveCatalog c;
  c.add({"arm_move",
         "Move the end effector to a pose relative to an object: P_goal = T_off * P_obj "
         "(eq. 2.1), along a DMP with joining (eqs. 2.2-2.8).",
         {
             role("target", {"free", "goal"}, true,
                  "a role, 'free' (a safe pose above the scene) or 'goal' (the invocation's goal "
                  "place)"),
             optional("offset", K::vector, D::length, vec(0, 0, 0, D::length),
                      "T_off's translation from the target point, world axes"),
             optional("along", K::vector, D::length, vec(0, 0, 0, D::length),
                      "a further offset in the target's own axes, x along its major axis: where "
                      "on a long object (a knife's handle) the hand goes"),
             [] {
               ParamSpec p = optional("from", K::frame, D::none, sym("center"),
                                      "the target's frame the move aims at (docs/dsl.md, Frames): center, top, "
                                      "bottom, rest (where a held object put on it comes to rest: an open vessel's "
                                      "floor), handle, head, or the frame its class declares; a handle on an object "
                                      "without one is its centre; over(ROLE): that object's x and y at the target's "
                                      "top (a place over one object at the height of another)");
               p.forms = {{"over", 1, {}}};
               p.excludes = {"over"};
               return p;
             }(),
             [] {
               ParamSpec p = choice("axes", {"world", "own", "hand"}, "world",
                                    "the axes of the offset and the heading: the world's, the target frame's own "
                                    "(x along the object's heading, z up), the hand's as it will be at the goal (z "
                                    "its approach, from the palm out between the fingers: (0, 0, -14 cm) stops "
                                    "14 cm short along it), or line(A, B): x along the horizontal line from role A "
                                    "(or the robot's base) to role B, y to its left, z up");
               p.forms = {{"line", 2, {"base"}}};
               p.excludes = {"away_from", "toward"};
               return p;
             }(),
             [] {
               ParamSpec p = optional("held", K::symbol, D::none, std::nullopt,
                                      "which point of what the hand holds goes to the target: center or "
                                      "bottom (default: its bottom onto a from = top surface, else its centre)");
               p.choices = {"center", "bottom"};
               return p;
             }(),
             choice("pose", {"current", "initial"}, "current",
                    "use the target's pose as perceived now or at the action's start"),
             choice("aim", {"hand", "tcp"}, "hand",
                    "what goes to the target point plus offset: the hand as its preshape aims it (a "
                    "striking hand's fingertip or knuckles, a flat object's grasp height) or what it "
                    "holds, or the tool centre point itself, the point the trace records (a T_off "
                    "learned from a recording)"),
             [] {
               ParamSpec p = role("away_from", {}, false,
                                  "older form of axes = line(this, target): the offset's x axis from this object "
                                  "towards the target");
               p.excludes = {"toward"};
               return p;
             }(),
             role("toward", {}, false,
                  "older form of axes = line(target, this): the offset's x axis from the target towards this object"),
             role("over", {}, false, "older form of from = over(this): this object's x and y at the target's top"),
             [] {
               ParamSpec p = role("bring", {}, false,
                                  "the hand moves this object (pushing or holding it) along the line from it to the "
                                  "target until the two meet: it aims at this object's frame `from`, moved that far, "
                                  "the offset in the line's axes (x along it); over and along do not apply");
               p.excludes = {"over", "along"};
               return p;
             }(),
             optional("yaw", K::quantity, D::angle, qty(0, D::angle),
                      "a turn of the hand about the vertical, after any turn to the target's major axis"),
             optional("heading", K::quantity, D::angle, std::nullopt,
                      "turn the hand about the vertical so that its x axis points this way, from the x "
                      "axis of `axes` (the world's with axes = hand), whatever way it pointed before: a "
                      "heading given wins over the turn to an elongated target"),
             [] {
               ParamSpec p = choice("prefer", {"tip"}, "",
                                    "turn the hand to a heading the robot declares: tip, its tip_heading, with which "
                                    "its wrist can tip what the hand holds about the hand's y axis, measured as a "
                                    "heading is (a posture preference of the robot, not the action's)");
               p.default_value.reset();
               p.excludes = {"heading"};
               return p;
             }(),
             [] {
               ParamSpec p = role("bearing", {}, false,
                                  "older form of axes = line(base, this) for the heading: the heading from the "
                                  "line from the robot's base to this object");
               p.needs = {"heading"};
               return p;
             }(),
             [] {
               ParamSpec p = role("facing", {}, false,
                                  "older form of axes = line(target, this), heading = 90 deg: the open side "
                                  "between the fingers (the hand's -y axis) faces this object");
               p.excludes = {"heading"};
               return p;
             }(),
             optional("max_force", K::quantity, D::force, std::nullopt,
                      "a guarded move: it stops where the force from outside on the hand (or on "
                      "what it holds) passes this"),
             optional("enter", K::quantity, D::length, std::nullopt,
                      "what the hand holds must end this far under the target's top (a spoon in a "
                      "cup), or the move fails: it was held back on the target"),
             choice("dmp", {"straight", "half_sine"}, "straight",
                    "the DMP's weights: zero (a straight line) or a half-sine bulge (Figure 2.6)"),
             optional("duration", K::quantity, D::time, qty(0, D::time),
                      "0: chosen from the distance and the robot's speed limits"),
         }});
  c.add({"arm_move_periodic",
         "Periodic motion around the current position (eqs. 2.10-2.12): "
         "x(t) = x(0) + a sin(wt) + b cos(wt) - b.",
         {
             optional("a", K::vector, D::length, vec(0, 0, 0, D::length), "sine amplitudes"),
             optional("b", K::vector, D::length, vec(0, 0, 0, D::length), "cosine amplitudes"),
             required("omega", K::quantity, D::angular_velocity, "angular frequency"),
             required("duration", K::quantity, D::time, "how long to move"),
             role("along", {}, false,
                  "take a and b in this object's axes, x along its major axis (a knife's blade), "
                  "instead of the world's"),
             optional("max_force", K::quantity, D::force, std::nullopt,
                      "a guarded motion: it stops where the force from outside on the hand (or on what "
                      "it holds) passes this"),
         }});
  {
    ParamSpec axis = required("axis", K::vector, D::none, "rotation axis, world frame");
    c.add({"arm_rotate",
           "Rotate the end effector about an axis through it (axis/angle), a special case of "
           "arm_move.",
           {axis, required("angle", K::quantity, D::angle, "rotation angle"),
            role("along", {}, false,
                 "take the axis in this object's axes instead of the world's: x along it (from its "
                 "handle towards its head, or its major axis), z up"),
            [] {
              ParamSpec p = choice("axes", {"world", "hand", "base"}, "world",
                                   "the axes the axis is in: the world's; the hand's own (z its approach: a roll of "
                                   "what it holds); or the robot base's towards the hand (x along the horizontal line "
                                   "from the base to the hand, z up: a turn about x tips the hand to take an object "
                                   "from the side, across that line)");
              p.excludes = {"along"};
              return p;
            }(),
            role("toward", {}, false,
                 "of the turn and its mirror (the opposite angle), the one after which the hand's "
                 "approach points more towards this object: a hand tipped to take something from "
                 "the side comes from the side away from it"),
            role("about", {}, false,
                 "turn about this object's middle instead of the grasp centre, the hand going round "
                 "it: a scoop held by its handle tips up where it lies"),
            optional("duration", K::quantity, D::time, qty(0, D::time),
                     "0: chosen from the angle and the speed limits"),
            optional("max_force", K::quantity, D::force, std::nullopt,
                      "a guarded motion: it stops where the force from outside on the hand (or on what "
                      "it holds) passes this")}});
  }
  c.add({"arm_exert",
         "Exert a force with parallel position/force control (eqs. 2.13-2.14); the force stays "
         "in effect alongside the following primitives of the same transition.",
         {required("force", K::vector, D::force, "F_des, world frame"),
          optional("duration", K::quantity, D::time, qty(0, D::time),
                   "0: until the transition ends")}});
  {
    ParamSpec shape = make_param("shape", ParamKind::grasp_type, Dimension::none,
                                 "a preshape of the robot (power, precision, …); default: the "
                                 "grasp of the handled object's class");
    c.add({"hand_preshape", "Move the hand to a preshape (thesis Figure 2.9).", {shape}});
  }
  c.add({"hand_grasp",
         "Close the fingers by velocity control until the tactile pads report contact.",
         {optional("speed", K::quantity, D::angular_velocity, qty(0.5, D::angular_velocity),
                   "finger joint speed")}});
  c.add({"hand_release", "Open the hand until the tactile pads report release.",
         {optional("speed", K::quantity, D::angular_velocity, qty(0.5, D::angular_velocity),
                   "finger joint speed")}});
  return c;
}

void PrimitiveCatalog::add(PrimitiveSignature signature) {
  std::string name = signature.name;
  signatures_.insert_or_assign(std::move(name), std::move(signature));
}

const PrimitiveSignature* PrimitiveCatalog::find(std::string_view name) const {
  auto it = signatures_.find(name);
  return it == signatures_.end() ? nullptr : &it->second;
}

std::vector<std::string> PrimitiveCatalog::names() const {
  std::vector<std::string> out;
  for (const auto& [name, sig] : signatures_) out.push_back(name);
  return out;
}

const Value* PrimitiveCall::arg(std::string_view arg_name) const {
  for (const Argument& a : args) {
    if (a.name == arg_name) return &a.value;
  }
  return nullptr;
}

double PrimitiveCall::number(std::string_view arg_name, double fallback) const {
  const Value* v = arg(arg_name);
  return v && v->quantity() ? v->quantity()->value : fallback;
}

double PrimitiveCall::number(std::string_view arg_name) const {
  const Value* v = arg(arg_name);
  if (!v || !v->quantity())
    throw std::logic_error(fmt::format("{}: '{}' is read as a number, and the call gives none", name, arg_name));
  return v->quantity()->value;
}

PrimitiveCall with_defaults(PrimitiveCall call, const PrimitiveSignature& signature) {
  for (const ParamSpec& p : signature.params) {
    if (p.default_value && !call.arg(p.name)) call.args.push_back({p.name, *p.default_value});
  }
  return call;
}

PrimitiveCall with_standard_defaults(PrimitiveCall call) {
  static const PrimitiveCatalog kStandard = PrimitiveCatalog::standard();
  const PrimitiveSignature* signature = kStandard.find(call.name);
  return signature ? with_defaults(std::move(call), *signature) : call;
}

std::string PrimitiveCall::symbol(std::string_view arg_name, std::string fallback) const {
  const Value* v = arg(arg_name);
  return v && v->symbol() ? v->symbol()->name : fallback;
}

std::vector<BindIssue> bind_call(const Call& call, const PrimitiveSignature& signature,
                                 const std::vector<std::string>& roles, PrimitiveCall& out) {
  std::vector<BindIssue> issues;
  out.name = call.name;
  out.args.clear();
  std::vector<std::string> names;
  for (const ParamSpec& p : signature.params) names.push_back(p.name);

  bool seen_named = false;
  std::size_t positional = 0;
  for (std::size_t i = 0; i < call.args.size(); ++i) {
    const Argument& a = call.args[i];
    const int index = static_cast<int>(i);
    const ParamSpec* spec = nullptr;
    if (a.name.empty()) {
      if (seen_named) {
        issues.push_back({index, "a positional argument cannot follow a named one"});
        continue;
      }
      if (positional >= signature.params.size()) {
        issues.push_back({index, fmt::format("{} takes at most {} argument{}", signature.name,
                                             signature.params.size(),
                                             signature.params.size() == 1 ? "" : "s")});
        continue;
      }
      spec = &signature.params[positional++];
    } else {
      seen_named = true;
      spec = signature.param(a.name);
      if (!spec) {
        issues.push_back({index, fmt::format("{} has no parameter '{}'{}", signature.name, a.name,
                                             did_you_mean(a.name, names))});
        continue;
      }
    }
    if (out.arg(spec->name)) {
      issues.push_back({index, fmt::format("'{}' is given twice", spec->name)});
      continue;
    }
    if (auto problem = check_value(*spec, a.value, roles); !problem.empty()) {
      issues.push_back({index, problem});
      continue;
    }
    out.args.push_back({spec->name, a.value});
  }
  const bool all_bound = std::none_of(issues.begin(), issues.end(), [](const BindIssue& b) { return b.arg >= 0; });
  for (const ParamSpec& p : signature.params) {
    if (p.required && !out.arg(p.name) && all_bound)
      issues.push_back({-1, fmt::format("{} needs '{}'", signature.name, p.name)});
  }
  if (!all_bound) return issues;
  // What a given parameter needs beside it, or leaves unused; reported where it is written.
  // out.args are in the order the call writes them.
  for (std::size_t i = 0; i < out.args.size(); ++i) {
    const ParamSpec* spec = signature.param(out.args[i].name);
    for (const std::string& needed : spec->needs) {
      if (!out.arg(needed))
        issues.push_back({static_cast<int>(i), fmt::format("'{}' needs '{}' beside it", spec->name, needed)});
    }
    for (const std::string& excluded : spec->excludes) {
      const auto other = std::find_if(out.args.begin(), out.args.end(), [&](const Argument& a) { return a.name == excluded; });
      if (other == out.args.end()) continue;
      const auto j = static_cast<std::size_t>(other - out.args.begin());
      issues.push_back({static_cast<int>(std::max(i, j)),
                        fmt::format("'{}' and '{}' cannot both be given: one of them would go unused", spec->name, excluded)});
    }
  }
  return issues;
}

}  // namespace lam
