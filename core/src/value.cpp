#include "lam/core/value.hpp"

#include <algorithm>

#include <fmt/format.h>

namespace lam {

CallBox::CallBox(Call call) : call_(std::make_unique<Call>(std::move(call))) {}
CallBox::CallBox(const CallBox& other) : call_(std::make_unique<Call>(*other.call_)) {}
CallBox& CallBox::operator=(const CallBox& other) {
  if (this != &other) call_ = std::make_unique<Call>(*other.call_);
  return *this;
}
CallBox::~CallBox() = default;

const Value* Call::arg(std::string_view arg_name) const {
  for (const Argument& a : args) {
    if (a.name == arg_name) return &a.value;
  }
  return nullptr;
}

namespace {
std::string number(double v) { return fmt::format("{:g}", v); }

/// The unit a dimension is shown in (SI, but degrees for angles) and the factor from SI.
std::pair<std::string_view, double> display_unit(Dimension d) {
  switch (d) {
    case Dimension::none: return {"", 1.0};
    case Dimension::length: return {"m", 1.0};
    case Dimension::angle: return {"deg", 180.0 / 3.14159265358979323846};
    case Dimension::mass: return {"kg", 1.0};
    case Dimension::time: return {"s", 1.0};
    case Dimension::force: return {"N", 1.0};
    case Dimension::torque: return {"Nm", 1.0};
    case Dimension::frequency: return {"Hz", 1.0};
    case Dimension::velocity: return {"m/s", 1.0};
    case Dimension::angular_velocity: return {"rad/s", 1.0};
    case Dimension::stiffness: return {"N/m", 1.0};
    case Dimension::damping: return {"Ns/m", 1.0};
    case Dimension::rotational_stiffness: return {"Nm/rad", 1.0};
  }
  return {"", 1.0};
}

std::string quantity(const Quantity& q) {
  const auto [unit, factor] = display_unit(q.dimension);
  return unit.empty() ? number(q.value) : number(q.value * factor) + " " + std::string(unit);
}

struct Printer {
  std::string operator()(const Quantity& q) const { return quantity(q); }
  std::string operator()(const Vector& v) const {
    // One unit after the parenthesis when all elements share it, as `(0, 0, 0.08) m`.
    const bool shared = !v.elements.empty() &&
                        std::all_of(v.elements.begin(), v.elements.end(), [&](const Quantity& q) {
                          return q.dimension == v.elements.front().dimension;
                        });
    std::string out = "(";
    for (std::size_t i = 0; i < v.elements.size(); ++i) {
      if (i) out += ", ";
      const Quantity& q = v.elements[i];
      out += shared ? number(q.value * display_unit(q.dimension).second) : quantity(q);
    }
    out += ")";
    if (shared && !display_unit(v.elements.front().dimension).first.empty())
      out += " " + std::string(display_unit(v.elements.front().dimension).first);
    return out;
  }
  std::string operator()(const Symbol& s) const { return s.name; }
  std::string operator()(const Text& t) const { return "\"" + t.text + "\""; }
  std::string operator()(const CallBox& c) const { return to_string(c.get()); }
};
}  // namespace

std::string to_string(const Value& value) { return std::visit(Printer{}, value.data); }

std::string to_string(const Call& call) {
  std::string out = call.name + "(";
  for (std::size_t i = 0; i < call.args.size(); ++i) {
    if (i) out += ", ";
    if (!call.args[i].name.empty()) out += call.args[i].name + " = ";
    out += to_string(call.args[i].value);
  }
  return out + ")";
}

std::string_view kind_name(const Value& value) {
  switch (value.data.index()) {
    case 0: return "a number";
    case 1: return "a vector";
    case 2: return "a name";
    case 3: return "a string";
    default: return "a call";
  }
}

}  // namespace lam
