#include "lam/learning/learned_primitive.hpp"

#include <cmath>

#include <fmt/format.h>

namespace lam::learning {

namespace {

/// A length in whole millimetres, written in cm: "10 cm", "-1.5 cm", "0".
std::string cm(double metres) {
  const double mm = std::round(metres * 1000.0);
  if (mm == 0.0) return "0";
  return fmt::format("{:g} cm", mm / 10.0);
}

std::string vector_cm(const Eigen::Vector3d& v) { return fmt::format("({}, {}, {})", cm(v.x()), cm(v.y()), cm(v.z())); }

std::string seconds(double s) { return fmt::format("{:g} s", std::max(0.1, std::round(s * 10.0) / 10.0)); }

std::string unit_vector(const Eigen::Vector3d& v) {
  auto c = [](double x) { return fmt::format("{:g}", std::round(x * 100.0) / 100.0 + 0.0); };
  return fmt::format("({}, {}, {})", c(v.x()), c(v.y()), c(v.z()));
}

}  // namespace

std::string_view type_name(PrimitiveType type) {
  switch (type) {
    case PrimitiveType::arm_move: return "arm_move";
    case PrimitiveType::arm_rotate: return "arm_rotate";
    case PrimitiveType::arm_move_periodic: return "arm_move_periodic";
    case PrimitiveType::arm_exert: return "arm_exert";
    case PrimitiveType::hand_preshape: return "hand_preshape";
    case PrimitiveType::hand_grasp: return "hand_grasp";
    case PrimitiveType::hand_release: return "hand_release";
  }
  return "?";
}

std::string LearnedPrimitive::kind() const {
  if (type == PrimitiveType::arm_move) return fmt::format("arm_move({})", target);
  return std::string(type_name(type));
}

std::string LearnedPrimitive::call() const {
  const double duration = t_end - t_start;
  switch (type) {
    case PrimitiveType::arm_move: {
      if (target == "free") return fmt::format("arm_move(free, duration = {})", seconds(duration));
      std::string args = target;
      if (initial) args += ", pose = initial";
      if (!over.empty()) args += ", from = over(" + over + ")";
      // What the recording measured: where the tool centre point went.
      args += ", aim = tcp";
      if (offset.norm() >= 0.0005) args += ", offset = " + vector_cm(offset);
      return fmt::format("arm_move({}, duration = {})", args, seconds(duration));
    }
    case PrimitiveType::arm_rotate:
      return fmt::format("arm_rotate(axis = {}, angle = {:g} deg, duration = {})", unit_vector(axis),
                         std::round(angle * 180.0 / M_PI), seconds(duration));
    case PrimitiveType::arm_move_periodic:
      return fmt::format("arm_move_periodic(a = {}{}, omega = {:g} rad/s, duration = {})", vector_cm(amplitude),
                         cosine.norm() >= 0.0005 ? ", b = " + vector_cm(cosine) : std::string(),
                         std::round(omega * 10.0) / 10.0, seconds(duration));
    case PrimitiveType::arm_exert:
      return fmt::format("arm_exert(force = ({:g} N, {:g} N, {:g} N))", std::round(force.x()) + 0.0,
                         std::round(force.y()) + 0.0, std::round(force.z()) + 0.0);
    case PrimitiveType::hand_preshape: return shape.empty() ? "hand_preshape()" : fmt::format("hand_preshape(shape = {})", shape);
    case PrimitiveType::hand_grasp: return "hand_grasp()";
    case PrimitiveType::hand_release: return "hand_release()";
  }
  return {};
}

}  // namespace lam::learning
