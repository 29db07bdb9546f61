#include "declaration_checks.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "lam/core/did_you_mean.hpp"
#include "lam/core/frames.hpp"

namespace lam::dsl {

/// frame = NAME(at = (x, y, z)): a length vector, and a name no shape frame has.
bool declared_frame_ok(ErrorHandler& h, const ast::Property& prop, const Call& c) {
  const Value* at = c.arg("at");
  const bool lengths = at && at->vector() && at->vector()->elements.size() == 3 &&
                       std::all_of(at->vector()->elements.begin(), at->vector()->elements.end(),
                                   [](const Quantity& x) { return dimension_fits(Dimension::length, x.dimension); });
  if (!lengths || c.args.size() != 1) {
    h.error(h.where(prop.value), fmt::format("frame '{}' needs at = (x, y, z): where it is, in the object's own axes "
                                             "from its centre, and nothing else", c.name));
    return false;
  }
  if (std::find(kShapeFrames.begin(), kShapeFrames.end(), c.name) != kShapeFrames.end()) {
    h.error(h.where(prop.value), fmt::format("frame '{}' is one every shape has; name it otherwise", c.name));
    return false;
  }
  return true;
}

/// Each argument of a frame parameter (arm_move's `from`) names a frame every shape has, or one a
/// class declares (docs/dsl.md). `bound` holds the arguments in the order `c` writes them.
bool frames_ok(ErrorHandler& h, const ast::Call& c, const PrimitiveCall& bound, const PrimitiveSignature& signature,
               const ClassLibrary& classes) {
  for (std::size_t i = 0; i < bound.args.size() && i < c.args.size(); ++i) {
    const Argument& a = bound.args[i];
    const ParamSpec* spec = signature.param(a.name);
    if (!spec || spec->kind != ParamKind::frame || !a.value.symbol()) continue;
    std::vector<std::string> known = kShapeFrames;
    for (const std::string& cls : classes.names()) {
      const Value* frame = classes.property(cls, "frame");
      if (frame && frame->call() && std::find(known.begin(), known.end(), frame->call()->name) == known.end())
        known.push_back(frame->call()->name);
    }
    const std::string& name = a.value.symbol()->name;
    if (std::find(known.begin(), known.end(), name) != known.end()) continue;
    h.error(h.where(c.args[i]), fmt::format("'{}' must be a frame: {}, not '{}'{}", a.name, fmt::join(known, ", "), name,
                                            did_you_mean(name, known)));
    return false;
  }
  return true;
}

/// arm = PLUGIN(urdf = "…"); hand = PLUGIN(urdf = "…"[, fingers = N][, tactile = pads | none]).
bool component_ok(ErrorHandler& h, const ast::Property& prop, const Call& c) {
  const bool hand = prop.name.name == "hand";
  const std::vector<std::string> known = hand ? std::vector<std::string>{"urdf", "fingers", "tactile", "grasp_force"}
                                              : std::vector<std::string>{"urdf"};
  const auto& ast_call = boost::get<x3::forward_ast<ast::Call>>(prop.value.get()).get();
  bool ok = true;
  for (std::size_t i = 0; i < c.args.size(); ++i) {
    const Argument& a = c.args[i];
    const auto where = i < ast_call.args.size() ? h.where(ast_call.args[i]) : h.where(prop.value);
    std::string problem;
    if (a.name.empty()) {
      problem = fmt::format("the {}'s settings are named: {} = …", prop.name.name, fmt::join(known, " = …, "));
    } else if (std::find(known.begin(), known.end(), a.name) == known.end()) {
      problem = fmt::format("unknown setting '{}' of the {}; it takes {}{}", a.name, prop.name.name, fmt::join(known, ", "),
                            did_you_mean(a.name, known));
    } else if (a.name == "urdf" && !a.value.text()) {
      problem = "'urdf' must be a string: the model's path, relative to this file";
    } else if (a.name == "fingers" && (!a.value.quantity() || a.value.quantity()->value < 1 ||
                                       a.value.quantity()->value != std::floor(a.value.quantity()->value))) {
      problem = "'fingers' must be a whole number of fingers, 1 or more";
    } else if (a.name == "grasp_force" && (!a.value.quantity() || a.value.quantity()->value <= 0.0 ||
                                           (!dimension_fits(Dimension::force, a.value.quantity()->dimension) &&
                                            !dimension_fits(Dimension::torque, a.value.quantity()->dimension)))) {
      problem = "'grasp_force' must be a positive force (N), or a torque (Nm) for fingers that turn";
    } else if (a.name == "tactile" && (!a.value.symbol() || (a.value.symbol()->name != "pads" && a.value.symbol()->name != "none"))) {
      problem = "'tactile' must be pads (the fingers have tactile pads) or none (the hand feels by its drives' force)";
    }
    if (!problem.empty()) {
      h.error(where, problem);
      ok = false;
    }
  }
  return ok;
}

/// NAME(q = (joint positions)[, close = (relative joint speeds)][, narrow = (relative joint speeds)][, height = length]
///      [, centre = (x, y, z) lengths][, opens = (x, y, z)]).
bool preshape_ok(ErrorHandler& h, const ast::Property& prop, const Call& c) {
  auto all = [](const Value* v, Dimension d) {
    return v && v->vector() && std::all_of(v->vector()->elements.begin(), v->vector()->elements.end(),
                                           [d](const Quantity& x) { return dimension_fits(d, x.dimension); });
  };
  const Value* q = c.arg("q");
  const Value* close = c.arg("close");
  const Value* narrow = c.arg("narrow");
  const Value* height = c.arg("height");
  const Value* centre = c.arg("centre");
  const Value* opens = c.arg("opens");
  // A revolute joint's position is an angle, a prismatic one's a length (a gripper's fingers).
  bool ok = q && q->vector() && std::all_of(q->vector()->elements.begin(), q->vector()->elements.end(), [](const Quantity& x) {
    return dimension_fits(Dimension::angle, x.dimension) || dimension_fits(Dimension::length, x.dimension);
  });
  for (const Argument& a : c.args)
    ok = ok && (a.name == "q" || a.name == "close" || a.name == "narrow" || a.name == "height" || a.name == "centre" ||
               a.name == "opens");
  for (const Value* v : {close, narrow})
    if (v) ok = ok && all(v, Dimension::none) && v->vector()->elements.size() == q->vector()->elements.size();
  if (height) ok = ok && height->quantity() && dimension_fits(Dimension::length, height->quantity()->dimension);
  if (centre) ok = ok && all(centre, Dimension::length) && centre->vector()->elements.size() == 3;
  if (opens)
    ok = ok && all(opens, Dimension::none) && opens->vector()->elements.size() == 3 &&
         std::any_of(opens->vector()->elements.begin(), opens->vector()->elements.end(), [](const Quantity& x) { return x.value != 0.0; });
  if (!ok)
    h.error(h.where(prop.value),
            fmt::format("preshape '{}' needs q = (joint positions: angles, or lengths for prismatic joints), and may "
                        "have close = (a relative speed per joint), narrow = (a relative speed per joint), height = (a length) "
                        "centre = (x, y, z) (lengths) and opens = (x, y, z) (a direction)",
                        c.name));
  return ok;
}

}  // namespace lam::dsl
