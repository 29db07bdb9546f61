// The instruction grammar (docs/compilation.md): the thesis's sentences (3.3.2, Table 3.4;
// Appendix C) and broken ones, each refused at the word it stopped at.

#include "lam/compile/instruction.hpp"

#include <gtest/gtest.h>

#include "lam/dsl/load.hpp"

namespace lam::compile {
namespace {

const dsl::Program& desk() {
  static const dsl::LoadResult loaded = [] {
    dsl::LoadOptions options;
    return dsl::load_source(R"(import "std.act"
scene desk {
  robot lwr_sdh
  object bottle1 : glass_bottle at (0.45, -0.25)
  object plate1 : plate_white at (0.65, 0.05)
  object box1 : box at (0.45, 0.3)
  object cup1 : yellow_cup at (0.35, 0.05)
  object cup2 : blue_cup at (0.3, -0.15)
  object spoon1 : black_spoon at (0.25, 0.25)
  object bowl1 : white_bowl at (0.2, 0.5)
})",
                            "desk.act", options);
  }();
  for (const auto& d : loaded.diagnostics) ADD_FAILURE() << d.message;
  return loaded.program;
}

Instruction parse(const std::string& text) {
  const dsl::Program& p = desk();
  return parse_instruction(text, p.ontology, p.scenes.at("desk"), p.classes);
}

/// The error's word and message for an instruction the grammar refuses.
std::pair<int, std::string> refusal(const std::string& text) {
  try {
    parse(text);
  } catch (const InstructionError& e) {
    return {e.word(), e.what()};
  }
  ADD_FAILURE() << "parsed: " << text;
  return {-1, ""};
}

TEST(Instruction, ShakeAndPutItOnIsOneShakeWithItsSecondary) {  // thesis Table 3.4
  const Instruction i = parse("Shake the bottle and put it on the plate.");
  ASSERT_EQ(i.actions.size(), 1u);
  EXPECT_EQ(i.actions[0].action, "shake");
  EXPECT_EQ(i.actions[0].roles, (std::map<Role, std::string>{{Role::main, "bottle1"}, {Role::secondary, "plate1"}}));
  EXPECT_EQ(i.actions[0].phrases.at(Role::main), "the bottle");
}

TEST(Instruction, AwayFromPicksTheVerbsApartAction) {  // Table C.1
  const Instruction i = parse("Push the bottle away from the box");
  ASSERT_EQ(i.actions.size(), 1u);
  EXPECT_EQ(i.actions[0].action, "push_apart");
  EXPECT_EQ(i.actions[0].roles, (std::map<Role, std::string>{{Role::main, "bottle1"}, {Role::primary, "box1"}}));
}

TEST(Instruction, TakeAndPlaceItIsOnePutDown) {  // Table C.2
  const Instruction i = parse("Take the bottle and place it into the box");
  ASSERT_EQ(i.actions.size(), 1u);
  EXPECT_EQ(i.actions[0].action, "put_on_top");
  EXPECT_EQ(i.actions[0].roles, (std::map<Role, std::string>{{Role::main, "bottle1"}, {Role::secondary, "box1"}}));
}

TEST(Instruction, ObjectsByNameClassOrCategoryWithOrWithoutArticle) {
  EXPECT_EQ(parse("Invert a bottle").actions[0].roles.at(Role::main), "bottle1");       // category
  EXPECT_EQ(parse("invert the glass bottle").actions[0].roles.at(Role::main), "bottle1");  // class
  EXPECT_EQ(parse("flip bottle1").actions[0].roles.at(Role::main), "bottle1");          // name, alias
  EXPECT_EQ(parse("Drop the yellow cup into the box").actions[0].roles.at(Role::main), "cup1");
  EXPECT_EQ(parse("insert the spoon into the blue cup").actions[0].roles.at(Role::secondary), "cup2");
  EXPECT_EQ(parse("drop the bottle into the bowl").actions[0].roles.at(Role::secondary), "bowl1");  // white_bowl's head noun
}

TEST(Instruction, AndChainsActionsAndItIsThePreviousMain) {
  const Instruction i = parse("Put the bottle on the plate and push it away from the box");
  ASSERT_EQ(i.actions.size(), 2u);
  EXPECT_EQ(i.actions[0].action, "put_on_top");
  EXPECT_EQ(i.actions[1].action, "push_apart");
  EXPECT_EQ(i.actions[1].roles.at(Role::main), "bottle1");
  EXPECT_EQ(i.actions[1].phrases.at(Role::main), "it");
}

TEST(Instruction, PrepositionsThatCompleteAVerbChooseItsAction) {
  EXPECT_EQ(parse("put the yellow cup over the bottle").actions[0].action, "put_over");
  EXPECT_EQ(parse("pick and place the bottle").actions[0].action, "pick_and_place");
}

TEST(Instruction, BrokenSentencesNameTheWordAndWhatWasExpected) {
  auto [word, message] = refusal("Fly the bottle");
  EXPECT_EQ(word, 1);
  EXPECT_NE(message.find("at 'Fly' (word 1): expected an action"), std::string::npos) << message;

  std::tie(word, message) = refusal("Shake the bottle quickly");
  EXPECT_EQ(word, 4);
  EXPECT_NE(message.find("at 'quickly' (word 4): expected 'and', a preposition"), std::string::npos) << message;

  std::tie(word, message) = refusal("Drop the cup into the box");
  EXPECT_EQ(word, 2);
  EXPECT_NE(message.find("'the cup' could be cup1 or cup2: name one"), std::string::npos) << message;

  std::tie(word, message) = refusal("Drop the bottle into the wastebasket");
  EXPECT_EQ(word, 6);
  EXPECT_NE(message.find("scene desk has no object called 'wastebasket'"), std::string::npos) << message;

  std::tie(word, message) = refusal("Shake the bottle on");
  EXPECT_EQ(word, 0);
  EXPECT_NE(message.find("ends where an object after 'on' was expected"), std::string::npos) << message;

  std::tie(word, message) = refusal("Drop the bottle into the box with the spoon");
  EXPECT_EQ(word, 7);
  EXPECT_NE(message.find("the spoon names a tool, and drop has none"), std::string::npos) << message;

  std::tie(word, message) = refusal("Take the bottle");
  EXPECT_EQ(word, 1);
  EXPECT_NE(message.find("'Take' is no action of the ontology by itself"), std::string::npos) << message;

  std::tie(word, message) = refusal("put it on the plate");
  EXPECT_EQ(word, 2);
  EXPECT_NE(message.find("'it' needs an object named before it"), std::string::npos) << message;

  std::tie(word, message) = refusal("shake the bottle and");
  EXPECT_NE(message.find("ends where an action after 'and' was expected"), std::string::npos) << message;

  std::tie(word, message) = refusal("shake the bottle from the plate from the box");
  EXPECT_EQ(word, 7);
  EXPECT_NE(message.find("the primary is named twice"), std::string::npos) << message;

  EXPECT_NE(refusal("").second.find("empty"), std::string::npos);
  EXPECT_NE(refusal("shake the \"bottle\"").second.find("unexpected '\"'"), std::string::npos);
}

}  // namespace
}  // namespace lam::compile
