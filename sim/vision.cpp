// The simulated camera (thesis 2.1.2.1): object poses with seeded noise, yaw of elongated objects,
// handles, surface gaps (touching from the contacts), and supports.

#include "world.hpp"

#include <cmath>

namespace lam::sim {

namespace {

class OdeVision final : public Perception {
 public:
  explicit OdeVision(World& w) : w_(w) {}
  std::vector<PerceivedObject> perceive() override {
    std::vector<PerceivedObject> out;
    std::normal_distribution<double> noise(0.0, 1.0);
    for (const World::Object& o : w_.objects) {
      if (o.removed || o.liquid >= 0) continue;
      const auto [lo, hi] = o.particles.empty() ? w_.aabb(o) : w_.liquid_box(o);
      PerceivedObject p;
      p.name = o.name;
      p.position = o.body ? vec(dBodyGetPosition(o.body)) : Eigen::Vector3d((lo + hi) / 2);
      if (!o.particles.empty()) {  // a liquid: where its particles are on average
        p.position.setZero();
        for (int k : o.particles) p.position += vec(dBodyGetPosition(w_.objects[k].body));
        p.position /= static_cast<double>(o.particles.size());
      }
      p.top = hi.z();
      p.bottom = lo.z();
      p.extent = (hi - lo) / 2;
      if ((o.body || !o.particles.empty()) && w_.position_noise > 0)
        p.position += w_.position_noise * Eigen::Vector3d(noise(w_.rng), noise(w_.rng), noise(w_.rng));
      const ObjectShape& shape = o.shape();
      if (const auto handle = shape.handle_centre(); handle && o.body) p.handle = body_pose(o.body) * *handle;
      if (o.is_vessel() && o.body && body_pose(o.body).linear()(2, 2) > 0.9) {  // standing, open side up
        p.floor = lo.z() + shape.wall;
        p.opening = shape.inner_radius();
      }
      if (shape.elongated() && o.body) {
        // The yaw of the major axis (thesis 2.1.2.1).
        const Eigen::Vector3d major = body_pose(o.body).linear() * Eigen::Vector3d::UnitX();
        p.yaw = std::atan2(major.y(), major.x()) + (w_.yaw_noise > 0 ? w_.yaw_noise * noise(w_.rng) : 0.0);
      }
      out.push_back(std::move(p));
    }
    return out;
  }
  std::optional<std::string> support_of(const std::string& object) const override { return w_.support_of(object); }
  double surface_distance(const std::string& a, const std::string& b) const override {
    const World::Object* x = w_.find(a);
    const World::Object* y = w_.find(b);
    if (!x || !y) return 1e9;
    const int i = static_cast<int>(x - w_.objects.data()), j = static_cast<int>(y - w_.objects.data());
    if (!x->particles.empty() && y->particles.empty()) return w_.liquid_distance(*x, j);
    if (!y->particles.empty() && x->particles.empty()) return w_.liquid_distance(*y, i);
    if (!x->particles.empty()) {  // two liquids: their particle clouds' boxes
      const auto [la, ha] = w_.liquid_box(*x);
      const auto [lb, hb] = w_.liquid_box(*y);
      return (la - hb).cwiseMax(lb - ha).cwiseMax(0.0).norm();
    }
    return w_.distance(i, j);
  }

 private:
  World& w_;
};

}  // namespace

std::unique_ptr<Perception> make_vision(World& w) { return std::make_unique<OdeVision>(w); }

}  // namespace lam::sim
