#include "lam/core/robot.hpp"

#include <algorithm>
#include <filesystem>

namespace lam {

namespace {
ParamSpec spec(std::string name, ParamKind kind, Dimension d, std::string doc, std::size_t size = 3) {
  ParamSpec p = make_param(std::move(name), kind, d, std::move(doc));
  p.size = size;
  return p;
}
}  // namespace

std::span<const ParamSpec> robot_property_specs() {
  using K = ParamKind;
  using D = Dimension;
  static const std::vector<ParamSpec> kProps = [] {
    std::vector<ParamSpec> p{
        spec("arm", K::call, D::none, "the arm: its plugin name and model, NAME(urdf = \"…\")"),
        spec("hand", K::call, D::none, "the hand: NAME(urdf = \"…\", fingers = N, tactile = pads | none)"),
        spec("base", K::vector, D::length, "the arm base in the world frame"),
        spec("tcp", K::vector, D::length, "the tool centre point (the grasp centre) from the arm's flange, flange frame"),
        spec("start", K::vector, D::length, "where the tool centre point starts and rests, from the base, the hand pointing down"),
        spec("posture", K::vector, D::angle, "the arm's preferred joint angles: the search for the start posture begins here, "
             "and the redundant elbow is held near the posture found", 0),
        spec("reach", K::quantity, D::length, "how far from the base, horizontally, the hand can go"),
        spec("preshape", K::call, D::none, "a grasp type's hand posture and closing: power(q = (…) deg, close = (…)); repeatable"),
        spec("grasp_threshold", K::quantity, D::force, "for 'grasped': the mean tactile force of every finger, or on a "
             "hand without tactile pads the force of its finger drives"),
        spec("contact_threshold", K::quantity, D::force, "external force along z for 'contact_z'"),
        spec("stiffness", K::vector, D::stiffness, "Cartesian translational stiffness k_c (eq. 2.9)"),
        spec("rotational_stiffness", K::vector, D::rotational_stiffness, "Cartesian rotational stiffness"),
        spec("damping_ratio", K::quantity, D::none, "Cartesian damping ratio"),
        spec("force_kp", K::quantity, D::none, "K_p of the force controller (eq. 2.14)"),
        spec("force_ki", K::quantity, D::none, "K_I of the force controller (eq. 2.14), 1/s"),
        spec("retries", K::quantity, D::none, "recoveries before an action fails"),
        spec("mount", K::symbol, D::none, "what carries the hand: arm (the default), or floating — a free-floating "
             "hand, as a virtual-reality demonstration moves it (lamrun demonstrate --operator vr)"),
    };
    p.back().choices = {"arm", "floating"};
    // The distance thresholds D_ij of thesis Table 2.3.
    for (const char* d : {"d11", "d21", "d51", "d52", "d61", "d62", "d71", "d72", "d81", "d91"})
      p.push_back(spec(d, K::quantity, D::length, "distance threshold of Table 2.3"));
    return p;
  }();
  return kProps;
}

RuleThresholds RobotDecl::thresholds() const {
  RuleThresholds d;
  d.d11 = number("d11", d.d11);
  d.d21 = number("d21", d.d21);
  d.d51 = number("d51", d.d51);
  d.d52 = number("d52", d.d52);
  d.d61 = number("d61", d.d61);
  d.d62 = number("d62", d.d62);
  d.d71 = number("d71", d.d71);
  d.d72 = number("d72", d.d72);
  d.d81 = number("d81", d.d81);
  d.d91 = number("d91", d.d91);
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

double RobotDecl::number(std::string_view name, double fallback) const {
  const Value* v = property(name);
  return v && v->quantity() ? v->quantity()->value : fallback;
}

Eigen::Vector3d RobotDecl::vector3(std::string_view name, const Eigen::Vector3d& fallback) const {
  const Value* v = property(name);
  if (!v || !v->vector() || v->vector()->elements.size() != 3) return fallback;
  const auto& e = v->vector()->elements;
  return {e[0].value, e[1].value, e[2].value};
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
