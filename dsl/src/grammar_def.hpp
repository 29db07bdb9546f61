#pragma once
// The `.act` grammar (docs/dsl.md, a contract). Expectation points (`>`) turn a wrong token into
// an error naming what was expected; the rules of whole items resynchronise after an error so one
// file can report many. Newlines are whitespace like any other: a row ends where the next begins.

#include <boost/spirit/home/x3.hpp>
#include <boost/spirit/home/x3/support/utility/annotate_on_success.hpp>

#include "ast.hpp"
#include "ast_adapted.hpp"
#include "error_handler.hpp"
#include "grammar.hpp"

namespace lam::dsl::grammar {

namespace x3 = boost::spirit::x3;
using x3::char_;
using x3::eoi;
using x3::eol;
using x3::lexeme;
using x3::lit;

// ---- what every rule does on success and on error

struct annotate_position {
  template <typename T, typename It, typename Context>
  void on_success(It const& first, It const& last, T& node, Context const& context) const {
    x3::get<error_handler_tag>(context).get().tag(node, first, last);
  }
};

/// For the rules of whole items (a row, a step, a property, an action…): report what was expected
/// and resume at the next item, so the rest of the file is still checked.
struct resync_on_error : annotate_position {
  template <typename It, typename Exception, typename Context>
  x3::error_handler_result on_error(It& first, It const& /*last*/, Exception const& x,
                                    Context const& context) const {
    ErrorHandler& handler = x3::get<error_handler_tag>(context).get();
    handler.expected(x.where(), x.which());
    const It start = handler.innermost_start(first);
    handler.pop_start();
    const It resume = handler.resync(start, x.where());
    if (resume == start || handler.too_many()) {
      first = resume;
      return x3::error_handler_result::fail;
    }
    first = resume;
    return x3::error_handler_result::accept;
  }
};

// ---- nesting guard: calls inside calls recurse; bound it before the stack runs out

template <typename Subject>
struct depth_guard_directive : x3::unary_parser<Subject, depth_guard_directive<Subject>> {
  using base_type = x3::unary_parser<Subject, depth_guard_directive<Subject>>;
  static bool const is_pass_through_unary = true;
  constexpr depth_guard_directive(Subject const& subject) : base_type(subject) {}

  template <typename It, typename Context, typename RContext, typename Attribute>
  bool parse(It& first, It const& last, Context const& context, RContext& rcontext,
             Attribute& attr) const {
    int& depth = x3::get<depth_tag>(context).get();
    if (depth >= kMaxNesting) throw NestingTooDeep{first};
    ++depth;
    struct Leave {
      int& d;
      ~Leave() { --d; }
    } leave{depth};
    return this->subject.parse(first, last, context, rcontext, attr);
  }
};

struct depth_guard_gen {
  template <typename Subject>
  constexpr depth_guard_directive<typename x3::extension::as_parser<Subject>::value_type> operator[](
      Subject const& subject) const {
    return {x3::as_parser(subject)};
  }
};
constexpr depth_guard_gen depth_guard{};

// ---- item start marker: where the item began, for the error handler's resynchronisation

template <typename Subject>
struct item_directive : x3::unary_parser<Subject, item_directive<Subject>> {
  using base_type = x3::unary_parser<Subject, item_directive<Subject>>;
  static bool const is_pass_through_unary = true;
  constexpr item_directive(Subject const& subject) : base_type(subject) {}

  template <typename It, typename Context, typename RContext, typename Attribute>
  bool parse(It& first, It const& last, Context const& context, RContext& rcontext,
             Attribute& attr) const {
    ErrorHandler& handler = x3::get<error_handler_tag>(context).get();
    x3::skip_over(first, last, context);
    handler.push_start(first);
    // On an expectation failure the rule's on_error pops the mark; otherwise it is popped here.
    const bool ok = this->subject.parse(first, last, context, rcontext, attr);
    handler.pop_start();
    return ok;
  }
};

struct item_gen {
  template <typename Subject>
  constexpr item_directive<typename x3::extension::as_parser<Subject>::value_type> operator[](
      Subject const& subject) const {
    return {x3::as_parser(subject)};
  }
};
constexpr item_gen item_mark{};

// ---- lexical

/// Decimal numbers as written: an optional sign, digits with an optional fraction, an optional
/// exponent. No "nan" or "inf"; the value is converted (and overflow reported) when lowering.
const auto digits = +char_("0-9");
const auto decimal = x3::raw[-char_("+-") >> ((digits >> -('.' >> *char_("0-9"))) | ('.' >> digits)) >>
                             -(char_("eE") >> -char_("+-") >> digits)];

const auto ident_start = char_("a-zA-Z_");
const auto ident_char = char_("a-zA-Z0-9_");
const auto kw = [](const char* word) { return lexeme[lit(word) >> !ident_char]; };

struct unit_symbols_type : x3::symbols<std::string> {
  unit_symbols_type() {
    for (const char* u : {"m", "cm", "mm", "deg", "rad", "s", "ms", "N", "Nm", "kg", "g", "Hz", "m/s",
                          "rad/s", "deg/s", "mm/s", "cm/s", "N/m", "Ns/m", "Nm/rad"})
      add(u, u);
  }
};
const unit_symbols_type unit_symbols;

// ---- rules

x3::rule<skipper_class> const skipper_rule = "whitespace";
x3::rule<class name_class, std::string> const name = "a name";
x3::rule<class ident_class, ast::Ident> const ident = "a name";
x3::rule<class role_name_class, ast::Ident> const role_name = "a role";
x3::rule<class str_class, ast::Str> const str = "a string";
x3::rule<class raw_str_class, std::string> const raw_str = "a string";
x3::rule<class unit_class, ast::Unit> const unit = "a unit";
x3::rule<class decimal_text_class, std::string> const decimal_text = "a number";
x3::rule<class number_class, ast::Number> const number = "a number";
x3::rule<class number_list_class, std::vector<ast::Number>> const number_list = "a number";
x3::rule<class vector_class, ast::Vector> const vector = "a vector";
x3::rule<class value_class, ast::Value> const value = "a value";
x3::rule<class call_class, ast::Call> const call = "a call";
x3::rule<class call_list_class, std::vector<ast::Call>> const call_list = "a primitive call";
x3::rule<class arg_list_class, std::vector<ast::Arg>> const arg_list = "an argument";
x3::rule<class ident_list_class, std::vector<ast::Ident>> const ident_list = "a name";
x3::rule<class category_path_class, std::vector<ast::Ident>> const category_path = "a category name";
x3::rule<class role_decl_list_class, std::vector<ast::RoleDecl>> const role_decl_list = "a role";
x3::rule<class rels_class, std::vector<ast::RelCell>> const rels = "a relation (N, T, A or *)";
x3::rule<class rule_numbers_class, std::vector<ast::Number>> const rule_numbers = "a rule number";
x3::rule<class binding_list_class, std::vector<ast::Property>> const binding_list = "a binding (name = value)";
x3::rule<class kw_at_class> const kw_at = "'at'";
x3::rule<class kw_in_class> const kw_in = "'in'";
x3::rule<class kw_when_class> const kw_when = "'when'";
x3::rule<class arg_class, ast::Arg> const arg = "an argument";
x3::rule<class property_class, ast::Property> const property = "a property (name = value)";
x3::rule<class category_class, ast::Category> const category = "a category";
x3::rule<class role_decl_class, ast::RoleDecl> const role_decl = "a role";
x3::rule<class roles_class, ast::Roles> const roles = "roles";
x3::rule<class rel_letter_class, std::string> const rel_letter = "a relation (N, T, A or *)";
x3::rule<class rel_class, ast::RelCell> const rel = "a relation (N, T, A or *)";
x3::rule<class row_end_class> const row_end = "a relation (N, T, A or *) or the end of the row";
x3::rule<class rules_end_class> const rules_end = "',' or the end of the row";
x3::rule<class sec_row_class, ast::SecRow> const sec_row = "an SEC row (role, role : relations)";
x3::rule<class sec_class, ast::Sec> const sec = "sec";
x3::rule<class step_class, ast::Step> const step = "a step (number : calls)";
x3::rule<class primitives_class, ast::Primitives> const primitives = "primitives";
x3::rule<class rule_row_class, ast::RuleRow> const rule_row = "a rules row (role, role : numbers)";
x3::rule<class rules_class, ast::Rules> const rules = "rules";
x3::rule<class literal_class, ast::Literal> const literal = "touching(a, b) or !touching(a, b)";
x3::rule<class pre_class, ast::Pre> const pre = "pre";
x3::rule<class effect_class, ast::Effect> const effect = "effect";
x3::rule<class param_class, ast::Param> const param = "param";
x3::rule<class action_item_class, ast::ActionItem> const action_item =
    "an action item (category, roles, sec, primitives, rules, pre, effect or param)";
x3::rule<class action_class, ast::Action> const action = "an action";
x3::rule<class class_class, ast::Class> const class_ = "a class";
x3::rule<class robot_class, ast::Robot> const robot = "a robot";
x3::rule<class scene_robot_class, ast::SceneRobot> const scene_robot = "a scene robot";
x3::rule<class object_block_class, std::vector<ast::Property>> const object_block = "'{'";
x3::rule<class scene_object_class, ast::SceneObject> const scene_object = "a scene object";
x3::rule<class scene_item_class, ast::SceneItem> const scene_item =
    "a scene item (robot, object or a setting)";
x3::rule<class scene_class, ast::Scene> const scene = "a scene";
x3::rule<class binding_class, ast::Property> const binding = "a binding (name = value)";
x3::rule<class invocation_class, ast::Invocation> const invocation = "an action invocation";
x3::rule<class condition_kind_class, ast::Ident> const condition_kind = "'time' or 'action'";
x3::rule<class fault_class, ast::Fault> const fault = "a fault";
x3::rule<class task_item_class, ast::TaskItem> const task_item = "an invocation or a fault";
x3::rule<class task_class, ast::Task> const task = "a task";
x3::rule<class goal_class, ast::Goal> const goal = "a goal";
x3::rule<class precondition_class, ast::Precondition> const precondition = "preconditions of an action";
x3::rule<class placement_word_class, ast::Ident> const placement_word = "'on', 'in' or 'beside'";
x3::rule<class placement_class, ast::Placement> const placement = "a placement (on, in or beside OBJECT)";
x3::rule<class expectation_class, ast::Expectation> const expectation = "expect N of M";
x3::rule<class case_binding_class, ast::CaseBinding> const case_binding = "a binding (role = class, or name = value)";
x3::rule<class case_class, ast::Case> const case_ = "a case";
x3::rule<class campaign_item_class, ast::CampaignItem> const campaign_item = "a campaign item (robot, case or a setting)";
x3::rule<class campaign_class, ast::Campaign> const campaign = "a campaign";
x3::rule<class import_class, ast::Import> const import = "an import";
item_type const item = "'import', 'action', 'class', 'robot', 'scene', 'task', 'goal', 'campaign' or 'pre'";

const auto comment = lexeme[(lit('#') | "//") >> *(char_ - eol)];
const auto skipper_rule_def = char_(" \t\r\n\f\v") | comment;

const auto name_def = lexeme[ident_start >> *ident_char];
const auto ident_def = name;
const auto role_name_def = name;
const auto raw_str_def = lexeme['"' > *(('\\' > char_("\\\"")) | (char_ - char_("\"\\\r\n"))) > '"'];
const auto str_def = raw_str;
const auto unit_def = lexeme[unit_symbols >> !(ident_char | '/')];
// A unit follows its number directly or after blanks on the same line: "8cm", "8 cm".
const auto decimal_text_def = decimal;
const auto number_def = lexeme[decimal_text >> -(x3::omit[*char_(" \t")] >> unit)];
const auto number_list_def = number >> *(',' > number);
const auto vector_def = ('(' >> number_list > ')') >> -lexeme[x3::omit[*char_(" \t")] >> unit];
const auto call_def = depth_guard[ident >> '(' > -arg_list > ')'];
const auto arg_list_def = arg >> *(',' > arg);
const auto call_list_def = call >> *(',' > call);
const auto ident_list_def = ident >> *(',' > ident);
const auto category_path_def = ident >> *('/' > ident);
const auto role_decl_list_def = role_decl >> *(',' > role_decl);
const auto rels_def = +rel;
const auto rule_numbers_def = number >> *(',' > number);
const auto binding_list_def = binding >> *(',' > binding);
const auto kw_at_def = kw("at");
const auto kw_in_def = kw("in");
const auto kw_when_def = kw("when");
const auto arg_def = -(ident >> '=') >> value;
const auto value_def = number | vector | call | ident | str;
const auto property_def = item_mark[ident > '=' > value];

const auto category_def = kw("category") > category_path;
const auto role_decl_def = role_name > -('=' > role_name);
const auto roles_def = kw("roles") > role_decl_list;
const auto rel_letter_def = x3::raw[lexeme[char_("NTA") >> !ident_char] | lit('*')];
const auto rel_def = rel_letter;
// A row ends where the next row (role ,) or the block's end begins.
const auto row_end_def = &(ident >> ',') | &lit(';') | &lit('}') | eoi;
const auto rules_end_def = row_end_def;
const auto sec_row_def = item_mark[(role_name > ',' > role_name > ':' > rels > row_end) >> -lit(';')];
const auto sec_def = kw("sec") > '{' > *sec_row > '}';
const auto step_def = item_mark[(number > ':' > call_list) >> -lit(';')];
const auto primitives_def = kw("primitives") > '{' > *step > '}';
const auto rule_row_def = item_mark[(role_name > ',' > role_name > ':' > rule_numbers > rules_end) >> -lit(';')];
const auto rules_def = kw("rules") > '{' > *rule_row > '}';
const auto literal_def = item_mark[(x3::matches['!'] >> kw("touching") > '(' > ident > ',' > ident > ')') >> -lit(';')];
const auto pre_def = kw("pre") > '{' > *literal > '}';
const auto effect_def = kw("effect") > '{' > *literal > '}';
const auto param_def = kw("param") > ident > '=' > value;
const auto action_item_def = item_mark[(category | roles | sec | primitives | rules | pre | effect | param) >> -lit(';')];
const auto action_def = item_mark[kw("action") > ident > -str > -(kw("aka") > ident_list) > '{' > *action_item > '}'];

const auto class__def = item_mark[kw("class") > ident > -(':' > ident) > '{' > *(property >> -lit(';')) > '}'];
const auto robot_def = item_mark[kw("robot") > ident > '{' > *(property >> -lit(';')) > '}'];

const auto scene_robot_def = kw("robot") > ident > -(kw_at > vector);
const auto object_block_def = '{' > *(property >> -lit(';')) > '}';
const auto scene_object_def =
    kw("object") > ident > ':' > ident > kw_at > vector > -(kw("yaw") > number) > -object_block;
const auto scene_item_def = item_mark[(scene_robot | scene_object | property) >> -lit(';')];
const auto scene_def = item_mark[kw("scene") > ident > '{' > *scene_item > '}'];

const auto binding_def = ident > '=' > value;
const auto invocation_def = ident >> '(' > -binding_list > ')';
const auto condition_kind_def = lexeme[(x3::string("time") | x3::string("action")) >> !ident_char];
const auto fault_def = kw("fault") > kw_when > condition_kind > number > -(kw("column") > number) > ':' > call;
const auto task_item_def = item_mark[(fault | invocation) >> -lit(';')];
const auto task_def = item_mark[kw("task") > ident > kw_in > ident > '{' > *task_item > '}'];

const auto goal_def = item_mark[kw("goal") > ident > kw_in > ident > '{' > *literal > '}'];
const auto import_def = item_mark[kw("import") > raw_str];
const auto precondition_def = item_mark[kw("pre") > ident > '{' > *literal > '}'];

const auto placement_word_def = lexeme[(x3::string("on") | x3::string("in") | x3::string("beside")) >> !ident_char];
const auto placement_def = placement_word > ident;
const auto expectation_def = kw("expect") > number > kw("of") > number;
const auto case_binding_def = ident > '=' > value > -placement;
const auto case__def = kw("case") > ident > '(' > -(case_binding % ',') > ')' > -expectation;
const auto campaign_item_def = item_mark[(scene_robot | case_ | property) >> -lit(';')];
const auto campaign_def = item_mark[kw("campaign") > ident > '{' > *campaign_item > '}'];

const auto item_def = import | action | class_ | robot | scene | task | goal | campaign | precondition;

BOOST_SPIRIT_DEFINE(skipper_rule, name, decimal_text, ident, number_list, rel_letter, call_list, arg_list, ident_list,
                    category_path, role_decl_list, rels, rule_numbers, binding_list, kw_at, kw_in, kw_when, role_name, str, raw_str, unit, number, vector, value,
                    call, arg, property, category, role_decl, roles, rel, row_end, rules_end, sec_row,
                    sec, step, primitives, rule_row, rules, literal, pre, effect, param, action_item,
                    action, class_, robot, scene_robot, object_block, scene_object, scene_item, scene,
                    binding, invocation, condition_kind, fault, task_item, task, goal, precondition, import, item)
// Two lists: one would pass the preprocessor's limit on a macro's arguments.
BOOST_SPIRIT_DEFINE(placement_word, placement, expectation, case_binding, case_, campaign_item, campaign)

// Positions for every node the lowering pass reports about.
struct ident_class : annotate_position {};
struct role_name_class : annotate_position {};
struct str_class : annotate_position {};
struct unit_class : annotate_position {};
struct number_class : annotate_position {};
struct vector_class : annotate_position {};
struct value_class : annotate_position {};
struct call_class : annotate_position {};
struct arg_class : annotate_position {};
struct category_class : annotate_position {};
struct role_decl_class : annotate_position {};
struct roles_class : annotate_position {};
struct rel_class : annotate_position {};
struct sec_class : annotate_position {};
struct primitives_class : annotate_position {};
struct rules_class : annotate_position {};
struct pre_class : annotate_position {};
struct effect_class : annotate_position {};
struct param_class : annotate_position {};
struct scene_robot_class : annotate_position {};
struct scene_object_class : annotate_position {};
struct condition_kind_class : annotate_position {};
struct binding_class : annotate_position {};
// Whole items resume after an error.
struct property_class : resync_on_error {};
struct sec_row_class : resync_on_error {};
struct step_class : resync_on_error {};
struct rule_row_class : resync_on_error {};
struct literal_class : resync_on_error {};
struct action_item_class : resync_on_error {};
struct scene_item_class : resync_on_error {};
struct task_item_class : resync_on_error {};
struct invocation_class : annotate_position {};
struct fault_class : annotate_position {};
struct action_class : resync_on_error {};
struct class_class : resync_on_error {};
struct robot_class : resync_on_error {};
struct scene_class : resync_on_error {};
struct task_class : resync_on_error {};
struct goal_class : resync_on_error {};
struct precondition_class : resync_on_error {};
struct placement_word_class : annotate_position {};
struct placement_class {};
struct expectation_class {};
struct case_binding_class : annotate_position {};
struct case_class : annotate_position {};
struct campaign_item_class : resync_on_error {};
struct campaign_class : resync_on_error {};
struct import_class : resync_on_error {};
struct item_class : annotate_position {};

}  // namespace lam::dsl::grammar

namespace lam::dsl {
grammar::item_type const& item() { return grammar::item; }
grammar::skipper_type const& skipper() { return grammar::skipper_rule; }
}  // namespace lam::dsl
