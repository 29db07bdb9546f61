#pragma once
// The lowering pass's own declarations, shared by its files (lower.cpp: the pass, names, classes
// and robots; lower_action.cpp; lower_scene.cpp; lower_task.cpp: tasks, faults and goals;
// lower_campaign.cpp). Not installed: lower.hpp is the interface.

#include <map>
#include <optional>
#include <set>
#include <span>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "ast_adapted.hpp"
#include "lower.hpp"

namespace lam::dsl::lowering {

std::vector<std::string> all_role_names();
std::vector<std::string> spec_names(std::span<const ParamSpec> specs);
const ParamSpec* find_spec(std::span<const ParamSpec> specs, std::string_view name);

/// Where something was first defined, for "already defined" notes.
struct Definition {
  ErrorHandler* handler = nullptr;
  Iterator where = nullptr;
};

/// The value of a number as written; ±infinity when it is out of range.
double to_double(const std::string& text);

/// A written value as the core model's Value, its numbers in SI units; `ok` turns false (with an
/// error at the number) when one is too large.
struct ValueLowering {
  using result_type = Value;
  ErrorHandler& h;
  bool& ok;

  Quantity number(const ast::Number& n, const ast::Unit* outer) const;
  Value operator()(const ast::Number& n) const { return Value{number(n, nullptr)}; }
  Value operator()(const ast::Vector& v) const;
  Value operator()(const x3::forward_ast<ast::Call>& c) const { return Value{CallBox(call(c.get()))}; }
  Value operator()(const ast::Ident& i) const { return Value{Symbol{i.name}}; }
  Value operator()(const ast::Str& s) const { return Value{Text{s.text}}; }
  Value operator()(const ast::Value& v) const { return boost::apply_visitor(*this, v.get()); }
  Call call(const ast::Call& c) const;
};

/// Checks a property against its spec; a call-valued property is also bound to its signature.
bool check_property(ErrorHandler& h, const ast::Property& p, const ParamSpec& spec, const Value& v,
                    std::span<const PrimitiveSignature> call_signatures = {});

/// True when a primitive of the action moves to the invocation's goal place (arm_move(goal)).
bool uses_goal(const ActionDef& action);

/// What an invocation of the action (or a campaign's case) may bind: its roles but the
/// manipulator, its parameters, and `goal` when it moves to one.
std::vector<std::string> binding_names(const ActionDef& action);

/// Binds `name = value` of an invocation or case to one of the action's parameters, in `params`;
/// false, with the error at the binding, when the action has no such parameter or it is of
/// another kind.
bool bind_parameter(ErrorHandler& h, const ast::Ident& name, const ast::Value& written, const ActionDef& action,
                    Value v, std::map<std::string, Value>& params);

/// The pass over all files' items (lower()): one object, so that what is defined in one file is
/// known when another uses it, and what failed to parse is not reported again where it is used.
class Lowerer {
 public:
  Lowerer(const PrimitiveCatalog& primitives, Program& program, std::string robot)
      : primitives_(primitives), p_(program), robot_override_(std::move(robot)) {}

  void run(const std::vector<ParsedFile*>& files);

 private:
  template <typename Node, typename F>
  void for_each(const std::vector<ParsedFile*>& files, F&& f) {
    for (ParsedFile* file : files) {
      for (const ParsedItem& item : file->items) {
        if (item.broken) continue;
        if (const Node* n = boost::get<Node>(&item.node.get())) f(*file->handler, *n);
      }
    }
  }

  // ---- names (lower.cpp)
  void note_broken(const ast::Item& item);
  bool defined_twice(std::map<std::string, Definition>& seen, ErrorHandler& h, const ast::Ident& name,
                     std::string_view kind);
  std::optional<Role> role(ErrorHandler& h, const ast::Ident& id);
  /// Appended to an unknown name when the standard library is not loaded: the likely cause.
  std::string std_hint() const;
  const ActionDef* action_named(ErrorHandler& h, const ast::Ident& name);
  const Scene* scene_named(ErrorHandler& h, const ast::Ident& name);
  bool object_in(ErrorHandler& h, const Scene& scene, const ast::Ident& id, const std::string& name);
  std::optional<int> whole(ErrorHandler& h, const ast::Number& n, const char* what, int lowest);

  // ---- classes and robots (lower.cpp)
  void add_class(ErrorHandler& h, const ast::Class& c);
  void check_class(ErrorHandler& h, const ast::Class& c);
  /// Properties checked against their specs (a call-valued one bound to its signature) into `out`.
  void properties(ErrorHandler& h, const std::vector<ast::Property>& props, std::span<const ParamSpec> specs,
                  std::span<const PrimitiveSignature> call_signatures, std::string_view owner,
                  std::map<std::string, Value>& out);
  void add_robot(ErrorHandler& h, const ast::Robot& r);

  // ---- actions (lower_action.cpp)
  void add_action(ErrorHandler& h, const ast::Action& a);
  /// A literal of an action's `pre` or `effect` (or of a `pre ACTION` item) over its roles:
  /// `other` is allowed in a precondition, as `!touching(other, ROLE)`. Errors at the names.
  std::optional<Literal> action_literal(ErrorHandler& h, const ast::Literal& l, const ActionDef& action, bool precondition);
  /// `pre ACTION { … }`: preconditions added to an action defined anywhere.
  void add_preconditions(ErrorHandler& h, const ast::Precondition& p);

  // ---- scenes (lower_scene.cpp)
  std::optional<std::vector<double>> position(ErrorHandler& h, const ast::Vector& v, bool allow_xy);
  /// `robot NAME [at (x, y, z)]` of a scene or a campaign: one robot, declared.
  void robot_line(ErrorHandler& h, const ast::SceneRobot& r, const char* where, std::optional<std::string>& robot,
                  std::vector<double>& at);
  void add_scene(ErrorHandler& h, const ast::Scene& s);
  void scene_object(ErrorHandler& h, const ast::SceneObject& o, Scene& scene);
  void place_object(ErrorHandler& h, const ast::SceneObject& o, Scene& scene);
  /// Whether a backend can build the object (object_model); otherwise an error at `at` that says
  /// why, naming the classes that extend a category without a shape.
  bool buildable(ErrorHandler& h, Iterator at, const SceneObject& o);

  // ---- tasks, faults and goals (lower_task.cpp)
  void add_task(ErrorHandler& h, const ast::Task& t);
  /// The robot a task in `scene` runs on: --robot when it is declared, else the scene's; nullptr
  /// when neither names a declared robot.
  const RobotDecl* task_robot(const Scene& scene) const;
  /// The objects an invocation binds, and its goal, must be on the table and within the reach of
  /// the robot the task runs on: an error at the object (once per robot), or at the goal.
  void check_reach(ErrorHandler& h, const ast::Invocation& inv, const Invocation& bound, const Scene& scene);
  Invocation invocation(ErrorHandler& h, const ast::Invocation& inv, const ActionDef& action, const Scene& scene);
  /// The preshapes an action uses must be the robot's: named ones directly, and for
  /// hand_preshape() the `grasp` of the class of the object the hand takes.
  void check_preshapes(ErrorHandler& h, const ast::Invocation& inv, const ActionDef& action, const Scene& scene,
                       const Invocation& bound);
  /// Two roles bound to one object: their rows then describe the same object pairs and must agree.
  void check_same_object(ErrorHandler& h, Iterator at, const ActionDef& action, Role r1, Role r2,
                         const std::string& object);
  std::optional<Fault> fault_of(ErrorHandler& h, const ast::Fault& f, const std::vector<const ActionDef*>& actions,
                                const Scene* scene);
  bool check_fault_operation(ErrorHandler& h, const ast::Call& ast_call, const Call& c, const Scene* scene);
  void add_goal(ErrorHandler& h, const ast::Goal& g);

  // ---- campaigns (lower_campaign.cpp, docs/campaigns.md)
  /// `x = (35 cm, 65 cm)`: a range of lengths or angles, low to high.
  std::optional<std::pair<double, double>> range(ErrorHandler& h, const ast::Property& p, Dimension dimension);
  void add_campaign(ErrorHandler& h, const ast::Campaign& c);
  std::optional<CampaignCase> case_of(ErrorHandler& h, const ast::Case& k);

  const PrimitiveCatalog& primitives_;
  Program& p_;
  std::string robot_override_;  ///< --robot: tasks are checked against it, whatever their scene names
  std::map<std::string, Definition> classes_seen_, robots_seen_, actions_seen_, scenes_seen_, tasks_seen_, goals_seen_,
      campaigns_seen_;
  std::set<std::string> broken_actions_, broken_classes_, broken_robots_, broken_scenes_;
  bool std_loaded_ = false;  ///< whether std.act is among the files: if not, unknown names hint at it
  /// Per scene, where each object's position is written: its geometry problems are reported there.
  std::map<std::string, std::map<std::string, Definition>> object_sites_;
  std::set<std::tuple<std::string, std::string, std::string>> reach_reported_;  ///< (scene, object, robot)
  /// Per action, where each grasp type its primitive calls name is written (hand_preshape's shape).
  std::map<std::string, std::vector<std::pair<std::string, Definition>>> preshape_sites_;
  /// (action, robot, grasp type) already reported where the action names it.
  std::set<std::tuple<std::string, std::string, std::string>> preshapes_reported_;
  std::map<std::string, std::set<std::string>> broken_objects_;  // by scene
};

}  // namespace lam::dsl::lowering
