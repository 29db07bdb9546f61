#pragma once
// The position-tagged syntax tree of an `.act` file. Every node remembers where it came from so
// that the lowering pass can point at it. Private to lam::dsl: Spirit stays out of public headers.

#include <string>
#include <vector>

#include <boost/optional.hpp>
#include <boost/spirit/home/x3/support/ast/position_tagged.hpp>
#include <boost/spirit/home/x3/support/ast/variant.hpp>

namespace lam::dsl::ast {

namespace x3 = boost::spirit::x3;

struct Ident : x3::position_tagged {
  std::string name;
};

struct Str : x3::position_tagged {
  std::string text;
};

struct Unit : x3::position_tagged {
  std::string symbol;
};

struct Number : x3::position_tagged {
  std::string text;  ///< as written; converted when lowering, so overflow is reported there
  boost::optional<Unit> unit;
};

struct Vector : x3::position_tagged {
  std::vector<Number> elements;
  boost::optional<Unit> unit;  ///< applies to the elements written without one
};

struct Call;

struct Value : x3::variant<Number, Vector, x3::forward_ast<Call>, Ident, Str>, x3::position_tagged {
  using base_type::base_type;
  using base_type::operator=;
};

struct Arg : x3::position_tagged {
  boost::optional<Ident> name;
  Value value;
};

struct Call : x3::position_tagged {
  Ident name;
  std::vector<Arg> args;
};

/// `name = value`: class and robot properties, scene settings, invocation bindings.
struct Property : x3::position_tagged {
  Ident name;
  Value value;
};

// ---- actions

struct Category : x3::position_tagged {
  std::vector<Ident> path;
};

struct RoleDecl : x3::position_tagged {
  Ident role;
  boost::optional<Ident> same_as;
};

struct Roles : x3::position_tagged {
  std::vector<RoleDecl> decls;
};

struct RelCell : x3::position_tagged {
  std::string letter;  ///< "N", "T", "A" or "*"
};

struct SecRow : x3::position_tagged {
  Ident a;
  Ident b;
  std::vector<RelCell> cells;
};

struct Sec : x3::position_tagged {
  std::vector<SecRow> rows;
};

struct Step : x3::position_tagged {
  Number index;  ///< checked to be a whole number when lowering
  std::vector<Call> calls;
};

struct Primitives : x3::position_tagged {
  std::vector<Step> steps;
};

struct RuleRow : x3::position_tagged {
  Ident a;
  Ident b;
  std::vector<Number> rules;
};

struct Rules : x3::position_tagged {
  std::vector<RuleRow> rows;
};

struct Literal : x3::position_tagged {
  bool negated = false;
  Ident a;
  Ident b;
};

struct Pre : x3::position_tagged {
  std::vector<Literal> literals;
};

struct Effect : x3::position_tagged {
  std::vector<Literal> literals;
};

struct Param : x3::position_tagged {
  Ident name;
  Value value;
};

struct ActionItem : x3::variant<Category, Roles, Sec, Primitives, Rules, Pre, Effect, Param> {
  using base_type::base_type;
  using base_type::operator=;
};

struct Action : x3::position_tagged {
  Ident name;
  boost::optional<Str> title;
  boost::optional<std::vector<Ident>> aliases;
  std::vector<ActionItem> items;
};

// ---- classes, robots, scenes, tasks, goals

struct Class : x3::position_tagged {
  Ident name;
  boost::optional<Ident> parent;
  std::vector<Property> properties;
};

struct Robot : x3::position_tagged {
  Ident name;
  std::vector<Property> properties;
};

struct SceneRobot : x3::position_tagged {
  Ident name;
  boost::optional<Vector> at;
};

struct SceneObject : x3::position_tagged {
  Ident name;
  Ident cls;
  Vector at;
  boost::optional<Number> yaw;
  boost::optional<std::vector<Property>> properties;
};

struct SceneItem : x3::variant<SceneRobot, SceneObject, Property> {
  using base_type::base_type;
  using base_type::operator=;
};

struct Scene : x3::position_tagged {
  Ident name;
  std::vector<SceneItem> items;
};

struct Invocation : x3::position_tagged {
  Ident action;
  std::vector<Property> bindings;
};

/// `fault when time T : op(…)` or `fault when action I [column C] : op(…)`.
struct Fault : x3::position_tagged {
  Ident kind;  ///< "time" or "action"
  Number first;
  boost::optional<Number> column;
  Call operation;
};

struct TaskItem : x3::variant<Fault, Invocation> {
  using base_type::base_type;
  using base_type::operator=;
};

struct Task : x3::position_tagged {
  Ident name;
  Ident scene;
  std::vector<TaskItem> items;
};

struct Goal : x3::position_tagged {
  Ident name;
  Ident scene;
  std::vector<Literal> literals;
};

/// `main = blue_cup on box`: a role bound to a class, optionally placed on, in or beside another
/// of the case's roles or classes; or a parameter (`goal = free`, `force = 5 N`).
struct Placement {
  Ident how;  ///< on, in or beside
  Ident target;
};

struct CaseBinding : x3::position_tagged {
  Ident name;
  Value value;
  boost::optional<Placement> placement;
};

struct Expectation {
  Number successes;
  Number trials;
};

/// `case ACTION(bindings) [expect N of M]`.
struct Case : x3::position_tagged {
  Ident action;
  std::vector<CaseBinding> bindings;
  boost::optional<Expectation> expect;
};

struct CampaignItem : x3::variant<SceneRobot, Case, Property> {
  using base_type::base_type;
  using base_type::operator=;
};

struct Campaign : x3::position_tagged {
  Ident name;
  std::vector<CampaignItem> items;
};

struct Import : x3::position_tagged {
  std::string path;
};

/// `pre ACTION { literals }`: preconditions added to an action defined elsewhere (what
/// `lamrun plan --learn` writes).
struct Precondition : x3::position_tagged {
  Ident action;
  std::vector<Literal> literals;
};

struct Item : x3::variant<Import, Action, Class, Robot, Scene, Task, Goal, Campaign, Precondition> {
  using base_type::base_type;
  using base_type::operator=;
};

}  // namespace lam::dsl::ast
