#include "lam/compile/instruction.hpp"

#include <algorithm>
#include <cctype>
#include <optional>
#include <set>

#include <fmt/format.h>

#include "lam/core/did_you_mean.hpp"

namespace lam::compile {
namespace {

struct Token {
  std::string word;    ///< lower case
  std::string text;    ///< as written
  std::size_t offset;  ///< in the instruction
};

std::vector<Token> tokenize(std::string_view text) {
  std::vector<Token> out;
  std::size_t i = 0;
  while (i < text.size()) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (std::isspace(c) || c == ',' || c == '.' || c == ';' || c == '!') {
      ++i;
      continue;
    }
    if (!std::isalnum(c) && c != '_' && c != '-' && c != '\'') {
      throw InstructionError(static_cast<int>(out.size()) + 1, i,
                             fmt::format("unexpected '{}' at character {}: an instruction is words", text[i], i + 1));
    }
    const std::size_t start = i;
    while (i < text.size() && (std::isalnum(static_cast<unsigned char>(text[i])) || text[i] == '_' || text[i] == '-' ||
                               text[i] == '\''))
      ++i;
    Token t{std::string(text.substr(start, i - start)), std::string(text.substr(start, i - start)), start};
    std::transform(t.word.begin(), t.word.end(), t.word.begin(), [](unsigned char ch) { return std::tolower(ch); });
    out.push_back(std::move(t));
  }
  return out;
}

std::vector<std::string> words_of(std::string_view name) {
  std::vector<std::string> out;
  std::string word;
  for (const char ch : name) {
    const unsigned char c = static_cast<unsigned char>(ch);
    if (std::isalnum(c)) {
      word += static_cast<char>(std::tolower(c));
    } else if (!word.empty()) {
      out.push_back(word);
      word.clear();
    }
  }
  if (!word.empty()) out.push_back(word);
  return out;
}

std::string joined(const std::vector<std::string>& words, std::string_view sep) {
  std::string out;
  for (const std::string& w : words) out += (out.empty() ? "" : std::string(sep)) + w;
  return out;
}

/// A verb phrase of the ontology: the words of an id, an alias or a title.
struct VerbPhrase {
  std::vector<std::string> words;
  std::set<std::string> actions;
};

/// Words that take an object without being an action: "take the jar and place it into the box".
const std::vector<std::vector<std::string>> kTakeVerbs = {{"take"}, {"grab"}, {"pick", "up"}, {"get"}};

/// English verbs of the plain put-down, put_on_top, where no longer phrase of the ontology matches:
/// "put it on the tray", "place it into the box" (a preposition may still complete the verb: "put
/// the lid over the cup" is put_over).
const std::vector<std::string> kPutVerbs = {"put", "place", "set"};
const std::string kPutDown = "put_on_top";

const std::set<std::string> kDeterminers = {"the", "a", "an"};

class Parser {
 public:
  Parser(std::string_view text, const Ontology& ontology, const Scene& scene, const ClassLibrary& classes)
      : text_(text), tokens_(tokenize(text)), scene_(scene), classes_(classes), ontology_(ontology) {
    for (const ActionDef& a : ontology.actions()) {
      add_phrase(words_of(a.id), a.id);
      for (const std::string& alias : a.aliases) add_phrase(words_of(alias), a.id);
      if (!a.title.empty()) add_phrase(words_of(a.title), a.id);
    }
  }

  Instruction parse() {
    Instruction out;
    out.text = std::string(text_);
    if (tokens_.empty()) throw InstructionError(0, 0, "the instruction is empty: expected an action, e.g. 'shake the bottle'");
    std::vector<Clause> clauses;
    while (true) {
      clauses.push_back(clause(clauses));
      if (at_end()) break;
      if (tokens_[pos_].word != "and") throw expected("'and', a preposition (" + preposition_list() + ") or the end");
      ++pos_;
      if (at_end()) throw expected("an action after 'and'");
    }
    // "take X and put it on Y", "shake X and put it on Y": the put-down completes the action
    // before it, which ends by setting main down on a secondary it has not been given (thesis
    // Table 3.4 parses "Shake the bottle and put it on the tray" as one Shake).
    std::vector<Clause> merged;
    for (Clause& c : clauses) {
      if (!merged.empty() && c.main_is_it && completes(merged.back(), c)) {
        Clause& before = merged.back();
        if (before.take) {
          c.parsed.roles[Role::main] = before.parsed.roles.at(Role::main);
          c.parsed.phrases[Role::main] = before.parsed.phrases.at(Role::main);
          c.parsed.verb = before.parsed.verb + " … and " + c.parsed.verb;
          before = std::move(c);
        } else {
          for (const auto& [role, object] : c.parsed.roles)
            if (role != Role::main) {
              before.parsed.roles[role] = object;
              before.parsed.phrases[role] = c.parsed.phrases.at(role);
            }
          before.parsed.verb += " … and " + c.parsed.verb;
        }
        continue;
      }
      merged.push_back(std::move(c));
    }
    for (Clause& c : merged) {
      if (c.take)
        throw InstructionError(c.word, c.offset,
                               fmt::format("'{}' is no action of the ontology by itself: say what to do with {} "
                                           "('take the jar and put it on the tray')",
                                           c.parsed.verb, c.parsed.phrases.at(Role::main)));
      check_roles(c);
      out.actions.push_back(std::move(c.parsed));
    }
    return out;
  }

 private:
  struct Clause {
    ParsedAction parsed;
    bool take = false;       ///< "take X": an action only with what follows
    bool main_is_it = false;
    int word = 0;            ///< 1-based, of the verb
    std::size_t offset = 0;
    std::map<Role, std::pair<int, std::size_t>> role_words;  ///< where each role was named
  };

  void add_phrase(std::vector<std::string> words, const std::string& action) {
    if (words.empty()) return;
    for (VerbPhrase& p : phrases_)
      if (p.words == words) {
        p.actions.insert(action);
        return;
      }
    phrases_.push_back({std::move(words), {action}});
  }

  bool at_end() const { return pos_ >= tokens_.size(); }

  InstructionError expected(const std::string& what) const {
    if (at_end())
      return InstructionError(0, text_.size(), fmt::format("the instruction ends where {} was expected", what));
    const Token& t = tokens_[pos_];
    return InstructionError(static_cast<int>(pos_) + 1, t.offset,
                            fmt::format("at '{}' (word {}): expected {}", t.text, pos_ + 1, what));
  }

  bool matches(std::size_t at, const std::vector<std::string>& words) const {
    if (at + words.size() > tokens_.size()) return false;
    for (std::size_t i = 0; i < words.size(); ++i)
      if (tokens_[at + i].word != words[i]) return false;
    return true;
  }

  /// The longest verb phrase starting at `at` whose first words are `head` (empty: any).
  const VerbPhrase* longest_phrase(std::size_t at) const {
    const VerbPhrase* best = nullptr;
    for (const VerbPhrase& p : phrases_)
      if (matches(at, p.words) && (!best || p.words.size() > best->words.size())) best = &p;
    return best;
  }

  /// A phrase that is `verb` followed by `words` ("push" + "apart").
  const VerbPhrase* extended(const std::vector<std::string>& verb, const std::vector<std::string>& words) const {
    std::vector<std::string> all = verb;
    all.insert(all.end(), words.begin(), words.end());
    for (const VerbPhrase& p : phrases_)
      if (p.words == all) return &p;
    return nullptr;
  }

  std::optional<std::pair<std::string, Role>> preposition_at(std::size_t at) const {
    std::optional<std::pair<std::string, Role>> best;
    for (const auto& [words, role] : prepositions()) {
      const std::vector<std::string> w = words_of(words);
      if (matches(at, w) && (!best || w.size() > words_of(best->first).size())) best = {words, role};
    }
    return best;
  }

  std::string preposition_list() const {
    std::string out;
    for (std::size_t i = 0; i < prepositions().size() && i < 5; ++i) out += (i ? ", " : "") + prepositions()[i].first;
    return out + ", …";
  }

  std::string action_of(const VerbPhrase& p, std::size_t word) const {
    if (p.actions.size() > 1) {
      std::string list;
      for (const std::string& a : p.actions) list += (list.empty() ? "" : ", ") + a;
      throw InstructionError(static_cast<int>(word) + 1, tokens_[word].offset,
                             fmt::format("'{}' names several actions ({}): use one's id", joined(p.words, " "), list));
    }
    return *p.actions.begin();
  }

  Clause clause(const std::vector<Clause>& before) {
    Clause c;
    c.word = static_cast<int>(pos_) + 1;
    c.offset = tokens_[pos_].offset;
    const std::size_t verb_at = pos_;
    std::vector<std::string> verb_words;
    if (const VerbPhrase* p = longest_phrase(pos_)) {
      c.parsed.action = action_of(*p, pos_);
      verb_words = p->words;
    } else if (std::find(kPutVerbs.begin(), kPutVerbs.end(), tokens_[pos_].word) != kPutVerbs.end() &&
               ontology_.find(kPutDown)) {
      c.parsed.action = kPutDown;
      verb_words = {tokens_[pos_].word};
    } else {
      for (const auto& take : kTakeVerbs)
        if (matches(pos_, take)) {
          c.take = true;
          verb_words = take;
        }
      if (!c.take) {
        std::vector<std::string> names;
        for (const VerbPhrase& p : phrases_) names.push_back(joined(p.words, " "));
        const std::string hint = did_you_mean(tokens_[pos_].word, names);
        throw expected(fmt::format("an action of the ontology (shake, put on top, …; `lamrun list` lists them){}", hint));
      }
    }
    pos_ += verb_words.size();
    c.parsed.verb = verb_text(verb_at, pos_);

    // The object: main, with particles that complete a longer verb ("push the box apart").
    const std::size_t noun_at = pos_;
    std::vector<std::size_t> noun;
    while (!at_end() && tokens_[pos_].word != "and" && !preposition_at(pos_)) {
      if (!c.take) {
        const VerbPhrase* longer = nullptr;
        std::size_t length = 0;
        for (std::size_t k = pos_ + 1; k <= tokens_.size(); ++k) {
          std::vector<std::string> rest;
          for (std::size_t i = pos_; i < k; ++i) rest.push_back(tokens_[i].word);
          if (const VerbPhrase* p = extended(verb_words, rest)) longer = p, length = k - pos_;
        }
        if (longer) {
          c.parsed.action = action_of(*longer, pos_);
          verb_words = longer->words;
          c.parsed.verb += " … " + verb_text(pos_, pos_ + length);
          pos_ += length;
          continue;
        }
      }
      noun.push_back(pos_++);
    }
    if (noun.empty()) {
      pos_ = noun_at;
      throw expected(fmt::format("what to {} (an object of scene {}, or 'it')", c.parsed.verb, scene_.name));
    }
    name_role(c, Role::main, noun, before);

    // Prepositional phrases: primary, secondary, tool.
    while (!at_end() && tokens_[pos_].word != "and") {
      auto prep = preposition_at(pos_);
      if (!prep) throw expected("'and', a preposition (" + preposition_list() + ") or the end");
      const std::size_t prep_at = pos_;
      pos_ += words_of(prep->first).size();
      // A preposition that completes the verb: "put the lid over the cup" is put_over.
      if (!c.take) {
        std::vector<std::string> prep_words = words_of(prep->first);
        for (std::size_t k = prep_words.size(); k > 0; --k) {
          if (const VerbPhrase* p = extended(verb_words, {prep_words.begin(), prep_words.begin() + static_cast<long>(k)})) {
            c.parsed.action = action_of(*p, prep_at);
            verb_words = p->words;
            break;
          }
        }
      }
      if (prep->first == "away from" && !c.take) {
        // "push the bottle away from the jar": the action is the verb's "apart" one.
        if (const VerbPhrase* p = extended(verb_words, {"apart"})) {
          c.parsed.action = action_of(*p, prep_at);
          verb_words = p->words;
          c.parsed.verb += " … away";
        }
      }
      std::vector<std::size_t> words;
      while (!at_end() && tokens_[pos_].word != "and" && !preposition_at(pos_)) words.push_back(pos_++);
      if (words.empty()) throw expected(fmt::format("an object after '{}'", prep->first));
      if (c.role_words.count(prep->second)) {
        throw InstructionError(static_cast<int>(prep_at) + 1, tokens_[prep_at].offset,
                               fmt::format("at '{}' (word {}): the {} is named twice", tokens_[prep_at].text,
                                           prep_at + 1, role_name(prep->second)));
      }
      c.role_words[prep->second] = {static_cast<int>(prep_at) + 1, tokens_[prep_at].offset};
      name_role(c, prep->second, words, before);
    }
    return c;
  }

  std::string verb_text(std::size_t from, std::size_t to) const {
    std::string out;
    for (std::size_t i = from; i < to; ++i) out += (out.empty() ? "" : " ") + tokens_[i].text;
    return out;
  }

  /// The scene objects a noun names: an object's own name, else the objects of that class, else
  /// of that category (an ancestor class), else those whose class's name ends in the noun.
  std::vector<std::string> objects_named(const std::string& name) const {
    for (const SceneObject& o : scene_.objects)
      if (joined(words_of(o.name), "_") == name) return {o.name};
    std::vector<std::string> of_class, of_kind;
    for (const SceneObject& o : scene_.objects) {
      if (joined(words_of(o.cls), "_") == name) of_class.push_back(o.name);
      else if (classes_.find(name) && classes_.is_a(o.cls, name)) of_kind.push_back(o.name);
    }
    if (!of_class.empty()) return of_class;
    if (!of_kind.empty()) return of_kind;
    // The head noun of a class's name: "the box" for a cardboard_box, "the lid" for a mug_lid.
    std::vector<std::string> of_head;
    const std::vector<std::string> noun = words_of(name);
    for (const SceneObject& o : scene_.objects) {
      const std::vector<std::string> cls = words_of(o.cls);
      if (cls.size() > noun.size() && std::equal(noun.rbegin(), noun.rend(), cls.rbegin())) of_head.push_back(o.name);
    }
    return of_head;
  }

  void name_role(Clause& c, Role role, const std::vector<std::size_t>& words, const std::vector<Clause>& before) {
    std::size_t first = words.front();
    if (kDeterminers.count(tokens_[first].word) && words.size() > 1) ++first;
    const auto error = [&](std::size_t at, const std::string& message) {
      return InstructionError(static_cast<int>(at) + 1, tokens_[at].offset,
                              fmt::format("at '{}' (word {}): {}", tokens_[at].text, at + 1, message));
    };
    if (!c.role_words.count(role)) c.role_words[role] = {static_cast<int>(words.front()) + 1, tokens_[words.front()].offset};
    if (tokens_[first].word == "it") {
      if (before.empty()) throw error(first, "'it' needs an object named before it");
      if (first != words.back()) {
        pos_ = first + 1;
        throw expected("'and', a preposition (" + preposition_list() + ") or the end");
      }
      c.parsed.phrases[role] = verb_text(words.front(), words.back() + 1);
      c.parsed.roles[role] = before.back().parsed.roles.at(Role::main);
      if (role == Role::main) c.main_is_it = true;
      return;
    }
    // The longest run of words that names something; a word after it is where the grammar stopped.
    for (std::size_t last = words.back() + 1; last > first; --last) {
      std::vector<std::string> noun;
      for (std::size_t i = first; i < last; ++i) noun.push_back(tokens_[i].word);
      const std::vector<std::string> found = objects_named(joined(noun, "_"));
      if (found.empty()) continue;
      const std::string phrase = verb_text(words.front(), last);
      if (last <= words.back()) {
        pos_ = last;
        throw expected("'and', a preposition (" + preposition_list() + ") or the end");
      }
      if (found.size() > 1) {
        std::string list;
        for (std::size_t i = 0; i < found.size(); ++i) list += (i ? (i + 1 == found.size() ? " or " : ", ") : "") + found[i];
        throw error(words.front(), fmt::format("'{}' could be {}: name one", phrase, list));
      }
      c.parsed.phrases[role] = phrase;
      c.parsed.roles[role] = found.front();
      return;
    }
    std::vector<std::string> noun;
    for (std::size_t i = first; i <= words.back(); ++i) noun.push_back(tokens_[i].word);
    std::vector<std::string> names;
    for (const SceneObject& o : scene_.objects) names.push_back(o.name), names.push_back(o.cls);
    throw error(first, fmt::format("scene {} has no object called '{}' nor one of that class or category{}", scene_.name,
                                   joined(noun, " "), did_you_mean(joined(noun, "_"), names)));
  }

  /// Whether the put-down `c` ("put it on the tray") completes `before`.
  bool completes(const Clause& before, const Clause& c) const {
    if (c.parsed.action != kPutDown) return false;
    if (before.take) return true;
    const ActionDef* a = ontology_.find(before.parsed.action);
    if (!a || !a->has_role(Role::secondary) || before.parsed.roles.count(Role::secondary)) return false;
    for (const auto& [role, object] : c.parsed.roles)
      if (role != Role::main && !a->has_role(role)) return false;
    return true;
  }

  void check_roles(const Clause& c) const {
    const ActionDef* a = ontology_.find(c.parsed.action);
    for (const auto& [role, object] : c.parsed.roles) {
      if (a->has_role(role)) continue;
      const auto [word, offset] = c.role_words.at(role);
      throw InstructionError(word, offset,
                             fmt::format("at '{}' (word {}): {} names a {}, and {} has none (its roles: {})",
                                         tokens_[word - 1].text, word, c.parsed.phrases.at(role), role_name(role),
                                         a->id, roles_of(*a)));
    }
  }

  static std::string roles_of(const ActionDef& a) {
    std::string out;
    for (const RoleDecl& d : a.roles)
      if (d.role != Role::manipulator && !d.same_as) out += (out.empty() ? "" : ", ") + std::string(role_name(d.role));
    return out;
  }

  std::string_view text_;
  std::vector<Token> tokens_;
  const Scene& scene_;
  const ClassLibrary& classes_;
  const Ontology& ontology_;
  std::vector<VerbPhrase> phrases_;
  std::size_t pos_ = 0;
};

}  // namespace

const std::vector<std::pair<std::string, Role>>& prepositions() {
  static const std::vector<std::pair<std::string, Role>> table = {
      {"from", Role::primary},      {"away from", Role::primary}, {"off", Role::primary},
      {"on", Role::secondary},      {"onto", Role::secondary},    {"on top of", Role::secondary},
      {"into", Role::secondary},    {"in", Role::secondary},      {"inside", Role::secondary},
      {"over", Role::secondary},    {"to", Role::secondary},      {"with", Role::tool},
  };
  return table;
}

Instruction parse_instruction(std::string_view text, const Ontology& ontology, const Scene& scene,
                              const ClassLibrary& classes) {
  return Parser(text, ontology, scene, classes).parse();
}

}  // namespace lam::compile
