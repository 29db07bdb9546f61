#include "lam/core/units.hpp"

#include <array>
#include <numbers>

namespace lam {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;

// Longest symbols first, so a scanner that tries them in order takes "m/s" before "m".
constexpr std::array kUnits = {
    Unit{"Nm/rad", 1.0, Dimension::rotational_stiffness},
    Unit{"rad/s", 1.0, Dimension::angular_velocity},
    Unit{"deg/s", kDeg, Dimension::angular_velocity},
    Unit{"Ns/m", 1.0, Dimension::damping},
    Unit{"mm/s", 1e-3, Dimension::velocity},
    Unit{"cm/s", 1e-2, Dimension::velocity},
    Unit{"N/m", 1.0, Dimension::stiffness},
    Unit{"m/s", 1.0, Dimension::velocity},
    Unit{"deg", kDeg, Dimension::angle},
    Unit{"rad", 1.0, Dimension::angle},
    Unit{"mm", 1e-3, Dimension::length},
    Unit{"cm", 1e-2, Dimension::length},
    Unit{"ms", 1e-3, Dimension::time},
    Unit{"Nm", 1.0, Dimension::torque},
    Unit{"kg", 1.0, Dimension::mass},
    Unit{"Hz", 1.0, Dimension::frequency},
    Unit{"m", 1.0, Dimension::length},
    Unit{"s", 1.0, Dimension::time},
    Unit{"N", 1.0, Dimension::force},
    Unit{"g", 1e-3, Dimension::mass},
};
}  // namespace

std::string_view dimension_name(Dimension dimension) {
  switch (dimension) {
    case Dimension::none: return "a plain number";
    case Dimension::length: return "a length";
    case Dimension::angle: return "an angle";
    case Dimension::mass: return "a mass";
    case Dimension::time: return "a time";
    case Dimension::force: return "a force";
    case Dimension::torque: return "a torque";
    case Dimension::frequency: return "a frequency";
    case Dimension::velocity: return "a velocity";
    case Dimension::angular_velocity: return "an angular velocity";
    case Dimension::stiffness: return "a stiffness";
    case Dimension::damping: return "a damping";
    case Dimension::rotational_stiffness: return "a rotational stiffness";
  }
  return "?";
}

std::span<const Unit> all_units() { return kUnits; }

std::optional<Unit> find_unit(std::string_view symbol) {
  for (const Unit& unit : kUnits) {
    if (unit.symbol == symbol) return unit;
  }
  return std::nullopt;
}

}  // namespace lam
