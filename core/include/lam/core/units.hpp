#pragma once
// Physical dimensions and the units the `.act` language knows (docs/dsl.md).

#include <optional>
#include <span>
#include <string_view>

namespace lam {

/// What a quantity measures. `none` is a plain number: SI base units, compatible with anything.
enum class Dimension {
  none,
  length,
  angle,
  mass,
  time,
  force,
  torque,
  frequency,
  velocity,
  angular_velocity,
  stiffness,            // N/m
  damping,              // N s/m
  rotational_stiffness, // Nm/rad
};

std::string_view dimension_name(Dimension dimension);

/// A unit symbol with the factor that converts a value in it to SI (metres, radians, kg, s, N).
struct Unit {
  std::string_view symbol;
  double to_si = 1.0;
  Dimension dimension = Dimension::none;
};

/// Every unit the language accepts, longest symbols first.
std::span<const Unit> all_units();
std::optional<Unit> find_unit(std::string_view symbol);

/// True when a value of dimension `given` may be used where `expected` is wanted. A number
/// without a unit (Dimension::none) is taken to be in SI units and fits any expectation.
constexpr bool dimension_fits(Dimension expected, Dimension given) {
  return given == Dimension::none || expected == Dimension::none || expected == given;
}

}  // namespace lam
