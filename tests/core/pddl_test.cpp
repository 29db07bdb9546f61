// The PDDL lamrun plan writes (docs/planning.md), read back with a small S-expression reader: the
// same operators, objects, initial state and goal as the planner's.

#include "lam/core/pddl.hpp"

#include <algorithm>
#include <cctype>
#include <memory>
#include <set>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "fixtures.hpp"

namespace lam {
namespace {

/// An S-expression: an atom, or a list of them.
struct Sexp {
  std::string atom;
  std::vector<Sexp> list;
  bool is_list = false;
  const Sexp& operator[](std::size_t i) const { return list.at(i); }
};

Sexp read(const std::string& text, std::size_t& at) {
  while (at < text.size() && std::isspace(static_cast<unsigned char>(text[at]))) ++at;
  if (at >= text.size()) throw std::runtime_error("unexpected end");
  Sexp out;
  if (text[at] == '(') {
    out.is_list = true;
    ++at;
    for (;;) {
      while (at < text.size() && std::isspace(static_cast<unsigned char>(text[at]))) ++at;
      if (at >= text.size()) throw std::runtime_error("unclosed (");
      if (text[at] == ')') {
        ++at;
        return out;
      }
      out.list.push_back(read(text, at));
    }
  }
  if (text[at] == ')') throw std::runtime_error("unexpected )");
  while (at < text.size() && !std::isspace(static_cast<unsigned char>(text[at])) && text[at] != '(' && text[at] != ')')
    out.atom += text[at++];
  return out;
}

Sexp read(const std::string& text) {
  std::size_t at = 0;
  Sexp s = read(text, at);
  while (at < text.size() && std::isspace(static_cast<unsigned char>(text[at]))) ++at;
  if (at != text.size()) throw std::runtime_error("text after the expression");
  return s;
}

/// A section of a define: (:name ...).
const Sexp* section(const Sexp& define, const std::string& name) {
  for (const Sexp& s : define.list)
    if (s.is_list && !s.list.empty() && s[0].atom == name) return &s;
  return nullptr;
}

/// A touching literal read back, its two sides in order (touching is symmetric).
using Fact = std::tuple<bool, std::string, std::string>;
Fact fact(bool touching, std::string a, std::string b) {
  if (b < a) std::swap(a, b);
  return {touching, a, b};
}
std::string role_of(const std::string& term) { return term == "hand" ? "manipulator" : term.substr(term[0] == '?' ? 1 : 0); }

/// `(or (has-room ?r) (forall (?o - movable) (or (= ?o ?p)… (not (touching ?o ?r)))))` read
/// back as !touching(other, r); every parameter of the action must be excluded.
Fact no_other(const Sexp& l, const std::vector<std::string>& parameters) {
  EXPECT_EQ(l[1][0].atom, "has-room");
  const Sexp& forall = l[2];
  EXPECT_EQ(forall[0].atom, "forall");
  EXPECT_EQ(forall[1][0].atom, "?o");
  EXPECT_EQ(forall[1][2].atom, "movable");
  const Sexp& body = forall[2];
  std::vector<std::string> excluded;
  for (std::size_t i = 1; i + 1 < body.list.size(); ++i) {
    EXPECT_EQ(body[i][0].atom, "=");
    excluded.push_back(role_of(body[i][2].atom));
  }
  EXPECT_EQ(excluded, parameters);
  const Sexp& touching = body.list.back()[1];
  EXPECT_EQ(touching[1].atom, "?o");
  EXPECT_EQ(touching[2].atom, l[1][1].atom);
  return fact(false, role_of(touching[2].atom), kOtherObject);
}

/// The touching literals of an (and ...), the parameters' distinctness left out.
std::set<Fact> facts(const Sexp& conjunction, bool terms_are_roles, const std::vector<std::string>& parameters = {}) {
  std::set<Fact> out;
  for (const Sexp& l : conjunction.list) {
    if (!l.is_list) continue;
    if (l[0].atom == "or") {
      out.insert(no_other(l, parameters));
      continue;
    }
    const bool negated = l[0].atom == "not";
    const Sexp& p = negated ? l[1] : l;
    if (p[0].atom == "=") continue;
    EXPECT_EQ(p[0].atom, "touching");
    const auto name = [&](const std::string& t) { return terms_are_roles ? role_of(t) : t; };
    out.insert(fact(!negated, name(p[1].atom), name(p[2].atom)));
  }
  return out;
}

std::set<Fact> facts(const std::vector<Literal>& literals) {
  std::set<Fact> out;
  for (const Literal& l : literals) out.insert(fact(l.touching, l.a, l.b));
  return out;
}

/// Figure 4.5's problem, with put on top's learned precondition or without.
PlanningProblem apples(bool learned) {
  PlanningProblem p = test::apples_and_box();
  if (learned) p.actions[0].preconditions.push_back({false, kOtherObject, "secondary"});
  return p;
}

class Pddl : public ::testing::TestWithParam<bool> {};
INSTANTIATE_TEST_SUITE_P(Learned, Pddl, ::testing::Bool());

TEST_P(Pddl, TheDomainReadsBackAsTheSameOperators) {
  const PlanningProblem p = apples(GetParam());
  const Sexp domain = read(pddl_domain(p, "lam"));
  ASSERT_TRUE(domain.is_list);
  EXPECT_EQ(domain[0].atom, "define");
  EXPECT_EQ(domain[1][1].atom, "lam");
  const Sexp* requirements = section(domain, ":requirements");
  ASSERT_NE(requirements, nullptr);
  std::set<std::string> asked;
  for (const Sexp& r : requirements->list) asked.insert(r.atom);
  for (const char* r : {":strips", ":typing", ":equality", ":negative-preconditions"}) EXPECT_TRUE(asked.count(r)) << r;
  for (const char* r : {":disjunctive-preconditions", ":universal-preconditions"})
    EXPECT_EQ(asked.count(r), GetParam() ? 1u : 0u) << r << ": only where `other` needs it";
  std::size_t actions = 0;
  for (const Sexp& s : domain.list) {
    if (!s.is_list || s[0].atom != ":action") continue;
    const auto op = std::find_if(p.actions.begin(), p.actions.end(), [&](const PlannerAction& a) { return a.id == s[1].atom; });
    ASSERT_NE(op, p.actions.end()) << s[1].atom;
    ++actions;
    // :parameters (?main - movable ?primary - thing ...), in the operator's order.
    const Sexp& params = s[3];
    std::vector<std::string> names;
    for (std::size_t i = 0; i < params.list.size(); i += 3) {
      names.push_back(role_of(params[i].atom));
      EXPECT_EQ(params[i + 1].atom, "-");
      const bool supported = std::count(op->supported.begin(), op->supported.end(), names.back()) > 0;
      EXPECT_EQ(params[i + 2].atom, names.back() == "main" || supported ? "movable" : "thing") << names.back();
    }
    EXPECT_EQ(names, op->parameters);
    EXPECT_EQ(facts(s[5], true, op->parameters), facts(op->preconditions)) << op->id;
    EXPECT_EQ(facts(s[7], true), facts(op->effects)) << op->id;
    // Every pair of parameters is distinct, as the planner binds them.
    const std::size_t n = op->parameters.size();
    EXPECT_EQ(std::count_if(s[5].list.begin(), s[5].list.end(), [](const Sexp& l) { return l.is_list && l[0].atom == "not" && l[1].is_list && l[1][0].atom == "="; }),
              static_cast<long>(n * (n - 1) / 2));
  }
  EXPECT_EQ(actions, p.actions.size());
}

TEST_P(Pddl, TheProblemReadsBackAsTheSameObjectsStateAndGoal) {
  const PlanningProblem p = apples(GetParam());
  const Sexp problem = read(pddl_problem(p, "apples", "lam"));
  EXPECT_EQ(section(problem, ":domain")->list.at(1).atom, "lam");
  const Sexp& objects = *section(problem, ":objects");
  std::vector<std::string> names;
  for (std::size_t i = 1; i < objects.list.size(); i += 3) {
    names.push_back(objects[i].atom);
    EXPECT_EQ(objects[i + 2].atom, objects[i].atom == "table" ? "fixed" : "movable") << objects[i].atom;
  }
  EXPECT_EQ(names, p.objects);
  Sexp init = *section(problem, ":init");
  init.list.erase(init.list.begin());
  // The fixed objects have room for more, where a precondition over `other` asks.
  std::vector<std::string> room;
  std::erase_if(init.list, [&](const Sexp& l) { return l[0].atom == "has-room" && (room.push_back(l[1].atom), true); });
  EXPECT_EQ(room, GetParam() ? std::vector<std::string>{"table"} : std::vector<std::string>{});
  std::set<Fact> state;
  for (const auto& [a, b] : p.initial.pairs()) state.insert(fact(true, a, b));
  EXPECT_EQ(facts(init, false), state);
  EXPECT_EQ(init.list.size(), 2 * state.size()) << "each pair both ways round";
  EXPECT_EQ(facts(section(problem, ":goal")->list.at(1), false), facts(p.goal));
}

TEST(PddlTyping, AnObjectKeptOutOfARoleIsSoInThePddl) {
  // Typing keeps the box out of put_on_top's secondary: a static predicate says who may be it.
  PlanningProblem p = test::apples_and_box();
  p.may_bind = [](const std::string& action, const std::string& role, const std::string& object) {
    return !(action == "put_on_top" && role == "secondary" && object == "box");
  };
  const std::string domain = pddl_domain(p, "lam"), problem = pddl_problem(p, "apples", "lam");
  EXPECT_NE(domain.find("(allowed-put_on_top-secondary ?x - object)"), std::string::npos) << domain;
  EXPECT_NE(domain.find("(allowed-put_on_top-secondary ?secondary)"), std::string::npos) << domain;
  EXPECT_EQ(domain.find("allowed-take_down"), std::string::npos) << "only what typing restricts";
  EXPECT_NE(problem.find("(allowed-put_on_top-secondary apple_red)"), std::string::npos) << problem;
  EXPECT_EQ(problem.find("(allowed-put_on_top-secondary box)"), std::string::npos) << problem;
  EXPECT_NO_THROW(read(domain));
  EXPECT_NO_THROW(read(problem));
}

TEST(PddlReader, RefusesWhatIsNotOneExpression) {
  EXPECT_THROW(read("(define (domain lam)"), std::runtime_error);
  EXPECT_THROW(read("(a))"), std::runtime_error);
}

}  // namespace
}  // namespace lam
