#pragma once
// Primitive signatures (thesis 2.1.1.4, 2.1.2.3) and calls of primitives inside an action.
//
// A signature declares each parameter with its kind, dimension and default, so a call in an
// `.act` file can be checked before anything runs. The standard seven come with lam; plugins
// add their own signatures to a catalog.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "lam/core/value.hpp"

namespace lam {

enum class ParamKind {
  quantity,  ///< a number with the parameter's dimension
  vector,    ///< a tuple of `size` numbers with the parameter's dimension
  symbol,    ///< a name; `choices` lists the accepted ones (empty: any name)
  role,      ///< a role of the action, or one of `choices` (e.g. free, goal)
  text,
  call,      ///< a call such as `sphere(radius = 4 cm)`; `choices` lists the accepted names
  frame,     ///< a frame of an object: one every shape has (center, top, …) or one a class declares
  grasp_type,  ///< one of the robot's grasp types (power, precision, …); left out, the grasp of the
               ///< handled object's class
};

/// A call form that a parameter accepts beside its plain values, its arguments roles of the
/// action (or one of `also`): arm_move's `axes = line(primary, main)` and `from = over(main)`.
struct RoleForm {
  std::string name;
  std::size_t roles = 1;           ///< how many role arguments, positional
  std::vector<std::string> also;   ///< names accepted beside the action's roles (`base`)
};

struct ParamSpec {
  std::string name;
  ParamKind kind = ParamKind::quantity;
  Dimension dimension = Dimension::none;
  std::size_t size = 3;              ///< for vectors; 0: any length
  std::vector<std::string> choices;  ///< for symbols and roles
  std::optional<Value> default_value;
  bool required = false;
  std::string doc;
  /// Parameters that must be given with this one (arm_move's `bearing` measures a `heading`).
  std::vector<std::string> needs;
  /// Parameters that cannot be given with this one: one of the two would go unused.
  std::vector<std::string> excludes;
  /// Call forms accepted beside the kind's own values (a symbol's choices, a frame's names).
  std::vector<RoleForm> forms;
};

/// A parameter with the given name, kind and dimension; the rest as the defaults above.
ParamSpec make_param(std::string name, ParamKind kind, Dimension dimension = Dimension::none,
                     std::string doc = {});

struct PrimitiveSignature {
  std::string name;
  std::string doc;
  std::vector<ParamSpec> params;  ///< positional arguments bind in this order

  const ParamSpec* param(std::string_view param_name) const;
};

/// The signatures known to a run: the standard seven and whatever plugins declare.
class PrimitiveCatalog {
 public:
  /// The seven primitives of thesis 2.1.2.3 with lam's parameters.
  static PrimitiveCatalog standard();

  void add(PrimitiveSignature signature);
  const PrimitiveSignature* find(std::string_view name) const;
  std::vector<std::string> names() const;

 private:
  std::map<std::string, PrimitiveSignature, std::less<>> signatures_;
};

/// A primitive call with its arguments bound to parameter names, as written: defaults are not
/// filled in, so that records of a run (ADTs, compiled and learned actions) keep the call as the
/// action gives it. A primitive reads it through with_defaults.
struct PrimitiveCall {
  std::string name;
  std::vector<Argument> args;  ///< each named

  const Value* arg(std::string_view arg_name) const;
  /// A number argument's value in SI units; `fallback` when it is not given (or is no number).
  double number(std::string_view arg_name, double fallback) const;
  /// A number argument's value in SI units; std::logic_error when the call has none (a primitive
  /// reading a parameter its signature gives no default, from a call not completed by with_defaults).
  double number(std::string_view arg_name) const;
  /// A symbol argument's name (a role, a preshape, …); `fallback` when it is not given.
  std::string symbol(std::string_view arg_name, std::string fallback = {}) const;
};

/// `call` with the signature's default for each parameter it leaves out: how a primitive reads its
/// call, so that each default is written once, in the signature.
PrimitiveCall with_defaults(PrimitiveCall call, const PrimitiveSignature& signature);
/// with_defaults against the standard seven's signatures (a call of another primitive as it is).
PrimitiveCall with_standard_defaults(PrimitiveCall call);

/// Why `value` does not fit `spec` (a sentence), or "" when it does. `roles` are the names a
/// role parameter accepts besides its own choices.
std::string check_value(const ParamSpec& spec, const Value& value,
                        const std::vector<std::string>& roles = {});

/// A problem binding a call to its signature; `arg` is the index of the offending argument in
/// the call as written, or -1 for the call as a whole.
struct BindIssue {
  int arg = -1;
  std::string message;
};

/// Binds the arguments of `call` to `signature`: positional ones in order, named ones by name.
/// Checks names, kinds, dimensions, vector sizes, symbol choices, required parameters, and what
/// each given parameter needs beside it or excludes.
/// `roles` are the names a role parameter accepts besides its own choices.
std::vector<BindIssue> bind_call(const Call& call, const PrimitiveSignature& signature,
                                 const std::vector<std::string>& roles, PrimitiveCall& out);

}  // namespace lam
