// A primitive plugin: `nod(depth = 2 cm, duration = 1 s)` moves the end effector down and back
// up along z. Copy this folder to start your own (docs/plugins.md).

#include <cmath>

#include "lam/core/primitive_runtime.hpp"

namespace {

/// The parameters, with their defaults: the one place those are written.
lam::PrimitiveSignature signature() {
  using lam::Dimension;
  lam::PrimitiveSignature s{"nod", "move the end effector down by `depth` and back up", {}};
  lam::ParamSpec depth = lam::make_param("depth", lam::ParamKind::quantity, Dimension::length, "how far down");
  depth.default_value = lam::Value{lam::Quantity{0.02, Dimension::length}};
  lam::ParamSpec duration = lam::make_param("duration", lam::ParamKind::quantity, Dimension::time, "down and up");
  duration.default_value = lam::Value{lam::Quantity{1.0, Dimension::time}};
  s.params = {depth, duration};
  return s;
}

class Nod : public lam::Primitive {
 public:
  void start(const lam::PrimitiveCall& call, lam::PrimitiveContext& context) override {
    static const lam::PrimitiveSignature kSignature = signature();
    const lam::PrimitiveCall args = lam::with_defaults(call, kSignature);  // what the call leaves out
    depth_ = args.number("depth");
    duration_ = args.number("duration");
    start_ = context.arm().pose();
    t_ = 0.0;
  }

  lam::PrimitiveStatus tick(lam::PrimitiveContext& context, double dt) override {
    t_ += dt;
    lam::motion::Pose goal = start_;
    goal.position.z() -= depth_ * std::sin(M_PI * std::min(t_ / duration_, 1.0));
    context.arm().command_pose(goal);
    return t_ >= duration_ ? lam::PrimitiveStatus::done() : lam::PrimitiveStatus::running();
  }

  void stop(lam::PrimitiveContext& context) override { context.arm().command_pose(context.arm().pose()); }

 private:
  lam::motion::Pose start_;
  double depth_ = 0.0, duration_ = 1.0, t_ = 0.0;
};

}  // namespace

LAM_PLUGIN(registrar) {
  registrar.add_primitive(signature(), [] { return std::make_unique<Nod>(); });
}
