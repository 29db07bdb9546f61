#include "action_context.hpp"

#include "lam/core/object_model.hpp"
#include "relation_monitor.hpp"

namespace lam::run {

ActionContext::ActionContext(Bindings bindings, Backend& backend, const Sensor& grasped)
    : b_(std::move(bindings)), backend_(backend), grasped_(grasped) {
  // What the hand holds as the action begins (a tool kept from the last one) is held already.
  grasp_held_ = grasped_.read(backend_.arm(), backend_.hand());
}

void ActionContext::sense(double now) {
  if (!grasp_felt()) {
    stalled_since_.reset();
    grasp_held_ = false;
    return;
  }
  if (!stalled_since_) stalled_since_ = now;
  if (now - *stalled_since_ + 1e-9 >= kGraspSettle) grasp_held_ = true;
}

void ActionContext::aim_by(std::vector<PerceivedObject> picture, bool first) {
  snapshot_ = std::move(picture);
  if (first) {
    initial_ = snapshot_;
    latest_ = snapshot_;
  }
}

void ActionContext::see(std::vector<PerceivedObject> picture) {
  latest_ = std::move(picture);
  // The hand's orientation as it took hold: where a held object taken back is turned back to.
  if (!grasped()) grip_orientation_.reset();
  else if (!grip_orientation_) grip_orientation_ = backend_.arm().pose().orientation;
}

const PerceivedObject* ActionContext::object(Role role, bool at_start) const {
  auto it = b_.objects.find(role);
  if (it == b_.objects.end()) return nullptr;
  return find(at_start ? initial_ : snapshot_, it->second);
}

const PerceivedObject* ActionContext::seen(Role role) const {
  auto it = b_.objects.find(role);
  return it == b_.objects.end() ? nullptr : find(latest_, it->second);
}

std::optional<Eigen::Vector3d> ActionContext::goal() const {
  const PerceivedObject* main = object(Role::main, true);
  if (!main) return std::nullopt;
  const double half_height = main->top - main->position.z();
  if (auto it = b_.invocation.params.find("goal"); it != b_.invocation.params.end()) {
    const auto& e = it->second.vector()->elements;
    Eigen::Vector3d g(e[0].value, e[1].value, 0.0);
    if (e.size() > 2) {
      g.z() = e[2].value;
    } else {
      // On the secondary object (or what main stands on): its top, plus main's half height.
      const PerceivedObject* on = object(Role::secondary, false);
      if (!on) on = object(Role::main_support, false);
      g.z() = (on ? on->top : 0.0) + half_height;
    }
    return g;
  }
  const auto& params = b_.invocation.params;
  const Value* shift = params.count("shift") ? &params.at("shift")
                       : b_.action.params.count("shift") ? &b_.action.params.at("shift") : nullptr;
  if (!shift || !shift->vector()) return std::nullopt;
  const auto& e = shift->vector()->elements;
  // Where main started, moved by the shift, standing on the secondary (or its own support).
  const PerceivedObject* on = object(Role::secondary, false);
  if (!on) on = object(Role::main_support, false);
  Eigen::Vector3d g = main->position + Eigen::Vector3d(e[0].value, e.size() > 1 ? e[1].value : 0.0, 0.0);
  g.z() = (on ? on->top : main->position.z() - half_height) + half_height + (e.size() > 2 ? e[2].value : 0.0);
  return g;
}

std::string ActionContext::default_preshape() const {
  auto it = b_.objects.find(b_.action.handled());
  if (it == b_.objects.end()) return "power";
  const SceneObject* o = b_.scene.find(it->second);
  return o ? object_model(*o, b_.classes).grasp.value_or("power") : "power";
}

std::optional<DeclaredFrame> ActionContext::declared_frame(Role role) const {
  auto it = b_.objects.find(role);
  if (it == b_.objects.end()) return std::nullopt;
  // A cut piece (NAME.1) is of its object's class.
  const std::string& name = it->second;
  const SceneObject* o = b_.scene.find(name.substr(0, name.find('.')));
  return o ? object_model(*o, b_.classes).frame : std::nullopt;
}

std::optional<PrimitiveContext::Held> ActionContext::held() const {
  auto it = b_.objects.find(b_.action.handled());
  if (!grasped() || it == b_.objects.end()) return std::nullopt;
  const PerceivedObject* o = find(latest_, it->second);
  if (!o) return std::nullopt;
  return Held{b_.action.handled(), *o, grip_orientation_.value_or(backend_.arm().pose().orientation)};
}

}  // namespace lam::run
