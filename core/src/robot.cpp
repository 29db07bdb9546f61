#include "lam/core/robot.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include <fmt/format.h>

namespace lam {

namespace {
ParamSpec spec(std::string name, ParamKind kind, Dimension d, std::string doc, std::size_t size = 3) {
  ParamSpec p = make_param(std::move(name), kind, d, std::move(doc));
  p.size = size;
  return p;
}
/// A property with the value a robot that does not set it gets.
ParamSpec with_default(ParamSpec p, Value value) {
  p.default_value = std::move(value);
  return p;
}
Value quantity(double v, Dimension d) { return Value{Quantity{v, d}}; }
Value vector(double x, double y, double z, Dimension d) { return Value{Vector{{{x, d}, {y, d}, {z, d}}}}; }
}  // namespace

std::span<const ParamSpec> robot_property_specs() {
  using K = ParamKind;
  using D = Dimension;
  static const std::vector<ParamSpec> kProps = [] {
    std::vector<ParamSpec> p{
        spec("arm", K::call, D::none, "the arm: its plugin name and model, NAME(urdf = \"…\")"),
        spec("hand", K::call, D::none, "the hand: NAME(urdf = \"…\", fingers = N, tactile = pads | none)"),
        with_default(spec("base", K::vector, D::length, "the arm base in the world frame"), vector(0, 0, 0, D::length)),
        with_default(spec("tcp", K::vector, D::length, "the tool centre point (the grasp centre) from the arm's flange, flange frame"),
                     vector(0, 0, 0.15, D::length)),
        with_default(spec("start", K::vector, D::length, "where the tool centre point starts and rests, from the base, the hand pointing down"),
                     vector(0.40, 0.0, 0.45, D::length)),
        spec("posture", K::vector, D::angle, "the arm's preferred joint angles: the search for the start posture begins here, "
             "and the redundant elbow is held near the posture found", 0),
        with_default(spec("reach", K::quantity, D::length, "how far from the base, horizontally, the hand can go"),
                     quantity(0.85, D::length)),
        with_default(spec("tip_heading", K::quantity, D::angle, "a posture preference: the hand's heading (as arm_move's heading: "
                          "from the x axis of its axes, the world's by default) with which its wrist can tip what it holds "
                          "about the hand's y axis (arm_move(…, prefer = tip)); 180 deg: the hand's x axis along the world's -x"),
                     quantity(M_PI, D::angle)),
        spec("preshape", K::call, D::none, "a grasp type's hand posture and closing: power(q = (…) deg, close = (…)); repeatable"),
        with_default(spec("grasp_threshold", K::quantity, D::force, "for 'grasped': the mean tactile force of every finger, or on a "
                          "hand without tactile pads the force of its finger drives"),
                     quantity(0.5, D::force)),
        with_default(spec("contact_threshold", K::quantity, D::force, "external force along z for 'contact_z'"), quantity(3.0, D::force)),
        with_default(spec("stiffness", K::vector, D::stiffness, "Cartesian translational stiffness k_c (eq. 2.9)"),
                     vector(1500, 1500, 1500, D::stiffness)),
        with_default(spec("rotational_stiffness", K::vector, D::rotational_stiffness, "Cartesian rotational stiffness"),
                     vector(150, 150, 150, D::rotational_stiffness)),
        with_default(spec("damping_ratio", K::quantity, D::none, "Cartesian damping ratio"), quantity(0.7, D::none)),
        with_default(spec("force_kp", K::quantity, D::none, "K_p of the force controller (eq. 2.14)"), quantity(0.5, D::none)),
        with_default(spec("force_ki", K::quantity, D::none, "K_I of the force controller (eq. 2.14), 1/s"), quantity(4.0, D::none)),
        spec("retries", K::quantity, D::none, "recoveries before an action fails (default: the engine's, 3)"),
        spec("mount", K::symbol, D::none, "what carries the hand: arm (the default), or floating — a free-floating "
             "hand, as a virtual-reality demonstration moves it (lamrun demonstrate --operator vr)"),
    };
    p.back().choices = {"arm", "floating"};
    // The distance thresholds D_ij of thesis Table 2.3, their defaults the table's (lam/core/rules.hpp).
    const RuleThresholds table;
    for (const auto& [d, value] : {std::pair{"d11", table.d11}, {"d21", table.d21}, {"d51", table.d51}, {"d52", table.d52},
                                   {"d61", table.d61}, {"d62", table.d62}, {"d71", table.d71}, {"d72", table.d72},
                                   {"d81", table.d81}, {"d91", table.d91}})
      p.push_back(with_default(spec(d, K::quantity, D::length, "distance threshold of Table 2.3"), quantity(value, D::length)));
    return p;
  }();
  return kProps;
}

namespace {
/// The default of a robot property; std::logic_error for a property that has none (a reader
/// asking for a value no declaration need give).
const Value& property_default(std::string_view name) {
  for (const ParamSpec& p : robot_property_specs()) {
    if (p.name == name && p.default_value) return *p.default_value;
  }
  throw std::logic_error(fmt::format("the robot property '{}' has no default", name));
}
}  // namespace

RuleThresholds RobotDecl::thresholds() const {
  RuleThresholds d;
  d.d11 = number("d11");
  d.d21 = number("d21");
  d.d51 = number("d51");
  d.d52 = number("d52");
  d.d61 = number("d61");
  d.d62 = number("d62");
  d.d71 = number("d71");
  d.d72 = number("d72");
  d.d81 = number("d81");
  d.d91 = number("d91");
  return d;
}

const Value* RobotDecl::property(std::string_view name) const {
  for (const auto& [n, v] : properties) {
    if (n == name) return &v;
  }
  return nullptr;
}

bool RobotDecl::floating() const {
  const Value* v = property("mount");
  return v && v->symbol() && v->symbol()->name == "floating";
}

double RobotDecl::number(std::string_view name) const {
  const Value* v = property(name);
  if (!v || !v->quantity()) v = &property_default(name);
  return v->quantity()->value;
}

Eigen::Vector3d RobotDecl::vector3(std::string_view name) const {
  const Value* v = property(name);
  if (!v || !v->vector() || v->vector()->elements.size() != 3) v = &property_default(name);
  const auto& e = v->vector()->elements;
  return {e[0].value, e[1].value, e[2].value};
}

std::optional<int> RobotDecl::retries() const {
  const Value* v = property("retries");
  if (!v || !v->quantity()) return std::nullopt;
  return static_cast<int>(v->quantity()->value);
}

std::vector<double> RobotDecl::preshape(std::string_view name) const {
  for (const auto& [n, v] : properties) {
    if (n != "preshape" || !v.call() || v.call()->name != name) continue;
    const Value* q = v.call()->arg("q");
    std::vector<double> out;
    if (q && q->vector())
      for (const Quantity& x : q->vector()->elements) out.push_back(x.value);
    return out;
  }
  return {};
}

namespace {
const Call* preshape_call(const RobotDecl& r, std::string_view name) {
  for (const auto& [n, v] : r.properties) {
    if (n == "preshape" && v.call() && v.call()->name == name) return v.call();
  }
  return nullptr;
}
}  // namespace

namespace {
std::vector<double> preshape_vector(const RobotDecl& r, std::string_view name, std::string_view arg) {
  const Call* c = preshape_call(r, name);
  const Value* v = c ? c->arg(arg) : nullptr;
  std::vector<double> out;
  if (v && v->vector())
    for (const Quantity& x : v->vector()->elements) out.push_back(x.value);
  return out;
}
}  // namespace

std::vector<double> RobotDecl::preshape_closing(std::string_view name) const { return preshape_vector(*this, name, "close"); }

std::vector<double> RobotDecl::narrowing(std::string_view name, std::size_t joints) const {
  std::vector<double> out = preshape_vector(*this, name, "narrow");
  if (out.empty()) return closing(name, joints);
  out.resize(joints, 0.0);
  return out;
}

std::optional<Eigen::Vector3d> RobotDecl::preshape_centre(std::string_view name) const {
  const std::vector<double> c = preshape_vector(*this, name, "centre");
  if (c.size() != 3) return std::nullopt;
  return Eigen::Vector3d(c[0], c[1], c[2]);
}

Eigen::Vector3d RobotDecl::preshape_opens(std::string_view name) const {
  const std::vector<double> o = preshape_vector(*this, name, "opens");
  if (o.size() != 3) return -Eigen::Vector3d::UnitY();
  return Eigen::Vector3d(o[0], o[1], o[2]).normalized();
}

std::optional<double> RobotDecl::preshape_height(std::string_view name) const {
  const Call* c = preshape_call(*this, name);
  const Value* h = c ? c->arg("height") : nullptr;
  if (!h || !h->quantity()) return std::nullopt;
  return h->quantity()->value;
}

std::vector<double> RobotDecl::closing(std::string_view name, std::size_t joints) const {
  std::vector<double> out = preshape_closing(name);
  out.resize(joints, out.empty() ? 1.0 : 0.0);
  return out;
}

namespace {
const Value* hand_arg(const RobotDecl& r, std::string_view arg) {
  const Value* hand = r.property("hand");
  return hand && hand->call() ? hand->call()->arg(arg) : nullptr;
}
}  // namespace

int RobotDecl::fingers() const {
  const Value* v = hand_arg(*this, "fingers");
  return v && v->quantity() ? static_cast<int>(v->quantity()->value) : 0;
}

std::optional<bool> RobotDecl::tactile() const {
  const Value* v = hand_arg(*this, "tactile");
  if (!v || !v->symbol()) return std::nullopt;
  return v->symbol()->name == "pads";
}

double RobotDecl::grasp_force() const {
  const Value* v = hand_arg(*this, "grasp_force");
  return v && v->quantity() ? v->quantity()->value : 0.0;
}

std::vector<double> RobotDecl::posture() const {
  const Value* v = property("posture");
  std::vector<double> out;
  if (v && v->vector())
    for (const Quantity& x : v->vector()->elements) out.push_back(x.value);
  return out;
}

RobotDecl RobotDecl::placed_at(const std::vector<double>& at) const {
  if (at.size() < 2) return *this;
  RobotDecl out = *this;
  Vector v;
  for (double x : {at[0], at[1], at.size() > 2 ? at[2] : 0.0}) v.elements.push_back(Quantity{x, Dimension::length});
  auto it = std::find_if(out.properties.begin(), out.properties.end(), [](const auto& p) { return p.first == "base"; });
  if (it == out.properties.end()) out.properties.emplace_back("base", Value{std::move(v)});
  else it->second = Value{std::move(v)};
  return out;
}

std::vector<std::string> RobotDecl::preshapes() const {
  std::vector<std::string> out;
  for (const auto& [n, v] : properties) {
    if (n == "preshape" && v.call()) out.push_back(v.call()->name);
  }
  return out;
}

std::string RobotDecl::model_path(std::string_view component) const {
  const Value* v = property(component);
  const Value* urdf = v && v->call() ? v->call()->arg("urdf") : nullptr;
  if (!urdf || !urdf->text()) return {};
  const std::filesystem::path path(urdf->text()->text);
  return (path.is_absolute() || source_dir.empty() ? path : std::filesystem::path(source_dir) / path).string();
}

}  // namespace lam
