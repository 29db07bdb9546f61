#include "ode_backend.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "world.hpp"

namespace lam::sim {

// ---- the backend

OdeBackend::OdeBackend() = default;
OdeBackend::~OdeBackend() = default;

void OdeBackend::load(const WorldSpec& spec) {
  if (!spec.scene || !spec.classes || !spec.robot) throw std::invalid_argument("the world needs a scene, classes and a robot");
  init_ode();
  world_ = std::make_unique<World>();
  World& w = *world_;
  w.world = dWorldCreate();
  dWorldSetGravity(w.world, 0, 0, -9.81);
  dWorldSetERP(w.world, 0.2);
  dWorldSetCFM(w.world, 1e-6);
  dWorldSetQuickStepNumIterations(w.world, kSolverSweeps);
  dWorldSetContactSurfaceLayer(w.world, 5e-4);
  dWorldSetContactMaxCorrectingVel(w.world, 1.0);
  w.space = dSimpleSpaceCreate(nullptr);  // pairs in insertion order: runs are reproducible
  w.contact_group = dJointGroupCreate(0);
  w.contacts.reserve(kMaxContacts);
  w.rng.seed(spec.seed);
  dRandSetSeed(spec.seed);  // QuickStep shuffles its constraints with ODE's global generator
  const Scene& scene = *spec.scene;
  if (auto it = scene.properties.find("noise"); it != scene.properties.end() && it->second.quantity())
    w.position_noise = it->second.quantity()->value;
  if (auto it = scene.properties.find("yaw_noise"); it != scene.properties.end() && it->second.quantity())
    w.yaw_noise = it->second.quantity()->value;

  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translation() = spec.robot->base();  // as the scene placed it (RobotDecl::placed_at)
  w.classes = spec.classes;
  w.build_robot(*spec.robot, base);

  // The table first, then the objects in the order written, each resting on what is below it.
  std::vector<const SceneObject*> order;
  for (const SceneObject& o : scene.objects) {
    if (o.name == "table") order.insert(order.begin(), &o);
    else order.push_back(&o);
  }
  for (const SceneObject* o : order) {
    const bool rest = o->at.size() == 2;
    const Eigen::Vector3d p(o->at.size() > 0 ? o->at[0] : 0.0, o->at.size() > 1 ? o->at[1] : 0.0, o->at.size() > 2 ? o->at[2] : 0.0);
    ObjectModel model = object_model(*o, *spec.classes);
    if (model.liquid()) w.add_liquid(*o, std::move(model), p);
    else w.add_object(*o, std::move(model), p, rest);
  }
  w.join_parts();
  w.screw_lids_on();
  w.arm_driver = make_arm(w);
  w.hand_driver = make_hand(w);
  w.vision = make_vision(w);
  // Let the objects settle onto their supports before the clock starts.
  for (int k = 0; k < 200; ++k) w.step_once();
  w.time = 0.0;
}

void OdeBackend::step(double dt) {
  if (!world_) throw std::logic_error("the ODE world is not loaded");
  // Fixed 1 ms physics steps; a longer control tick runs several.
  const int n = std::max(1, static_cast<int>(std::lround(dt / kStep)));
  for (int k = 0; k < n; ++k) world_->step_once();
}

double OdeBackend::time() const { return world_ ? world_->time : 0.0; }

std::optional<std::string> OdeBackend::divergence() const {
  return world_ ? world_->divergence : std::nullopt;
}
ArmDriver& OdeBackend::arm() { return *world_->arm_driver; }
HandDriver& OdeBackend::hand() { return *world_->hand_driver; }
Perception& OdeBackend::perception() { return *world_->vision; }

std::vector<std::string> OdeBackend::objects() const {
  std::vector<std::string> out;
  for (const World::Object& o : world_->objects)
    if (!o.removed && o.liquid < 0) out.push_back(o.name);
  return out;
}

std::optional<std::string> OdeBackend::support_of(const std::string& object) const { return world_->support_of(object); }

std::optional<motion::Pose> OdeBackend::object_pose(const std::string& name) const {
  const World::Object* o = world_ ? world_->find(name) : nullptr;
  if (!o || !o->body) return std::nullopt;
  const Eigen::Isometry3d t = body_pose(o->body);
  return motion::Pose{t.translation(), Eigen::Quaterniond(t.linear())};
}

std::string OdeBackend::attached() const { return world_->attached >= 0 ? world_->objects[world_->attached].name : std::string(); }
std::size_t OdeBackend::contacts() const { return world_->contacts.size(); }

}  // namespace lam::sim

