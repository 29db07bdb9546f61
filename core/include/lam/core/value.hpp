#pragma once
// Values as the `.act` language writes them, after unit conversion: quantities, vectors, symbols,
// text and calls (a shape such as `sphere(radius = 4 cm)` or a primitive call).

#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "lam/core/units.hpp"

namespace lam {

/// A number in SI units with the dimension its unit gave it.
struct Quantity {
  double value = 0.0;
  Dimension dimension = Dimension::none;
};

/// A tuple of quantities; units may differ per element: `(4 cm, -3 cm, 0)`.
struct Vector {
  std::vector<Quantity> elements;
};

/// A bare identifier used as a value: a role, a preshape, an object or an option name.
struct Symbol {
  std::string name;
};

struct Text {
  std::string text;
};

struct Call;

/// A call held by value inside a Value (a Value is copyable; so is its call).
class CallBox {
 public:
  explicit CallBox(Call call);
  CallBox(const CallBox& other);
  CallBox& operator=(const CallBox& other);
  CallBox(CallBox&&) noexcept = default;
  CallBox& operator=(CallBox&&) noexcept = default;
  ~CallBox();
  const Call& get() const { return *call_; }

 private:
  std::unique_ptr<Call> call_;
};

struct Value {
  std::variant<Quantity, Vector, Symbol, Text, CallBox> data;

  const Quantity* quantity() const { return std::get_if<Quantity>(&data); }
  const Vector* vector() const { return std::get_if<Vector>(&data); }
  const Symbol* symbol() const { return std::get_if<Symbol>(&data); }
  const Text* text() const { return std::get_if<Text>(&data); }
  const Call* call() const {
    auto* box = std::get_if<CallBox>(&data);
    return box ? &box->get() : nullptr;
  }
};

/// `name = value`, or a positional argument when `name` is empty.
struct Argument {
  std::string name;
  Value value;
};

struct Call {
  std::string name;
  std::vector<Argument> args;

  /// The argument with this name, or nullptr.
  const Value* arg(std::string_view arg_name) const;
};

/// The value as it could be written in `.act`, in SI units (angles in degrees):
/// `0.5 rad/s`, `(0, 0, 0.08) m`, `sphere(radius = 0.04 m)`.
std::string to_string(const Value& value);
std::string to_string(const Call& call);

/// What kind of value it is, for messages: "a number", "a vector", "a name", "a string", "a call".
std::string_view kind_name(const Value& value);

}  // namespace lam
