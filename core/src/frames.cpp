#include "lam/core/frames.hpp"

#include <cmath>

#include <Eigen/Geometry>

namespace lam {

Eigen::Vector3d Frame::direction(const Eigen::Vector3d& local) const {
  return Eigen::AngleAxisd(heading, Eigen::Vector3d::UnitZ()) * local;
}

Eigen::Vector3d Frame::point(const Eigen::Vector3d& local) const { return origin + direction(local); }

double own_heading(const PerceivedObject& o) {
  if (o.handle && (o.position - *o.handle).head<2>().norm() > 1e-6) {
    const Eigen::Vector3d to_head = o.position - *o.handle;
    return std::atan2(to_head.y(), to_head.x());
  }
  return o.yaw.value_or(0.0);
}

double bottom_of(const PerceivedObject& o) { return o.bottom.value_or(2 * o.position.z() - o.top); }

std::optional<Frame> object_frame(const PerceivedObject& o, std::string_view name,
                                  const std::optional<DeclaredFrame>& declared) {
  Frame f;
  f.heading = own_heading(o);
  f.origin = o.position;
  if (name == "center") return f;
  if (name == "top" || name == "rest") {  // rest: the floor of a vessel is arm_move's choice
    f.origin.z() = o.top;
    return f;
  }
  if (name == "bottom") {
    f.origin.z() = bottom_of(o);
    return f;
  }
  if (name == "handle" || name == "head") {
    if (!o.handle) return std::nullopt;
    if (name == "handle") f.origin = *o.handle;
    return f;
  }
  if (declared && declared->name == name) {
    f.origin = f.point(declared->at);
    return f;
  }
  return std::nullopt;
}

std::vector<std::string> frame_names(const PerceivedObject& o, const std::optional<DeclaredFrame>& declared) {
  std::vector<std::string> out = {"center", "top", "bottom", "rest"};
  if (o.handle) out.insert(out.end(), {"handle", "head"});
  if (declared) out.push_back(declared->name);
  return out;
}

}  // namespace lam
