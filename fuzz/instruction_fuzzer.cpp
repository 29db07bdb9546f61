// Feeds arbitrary text to the instruction grammar (docs/compilation.md) over the standard library
// and a scene of several objects: it must return a parse or refuse with an InstructionError whose
// word and offset lie inside the text, never crash or hang; a parse must bind or refuse with a
// BindingError, and compile against an empty database.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "lam/compile/compiled_action.hpp"
#include "lam/compile/instruction.hpp"
#include "lam/compile/scene_analysis.hpp"
#include "lam/dsl/load.hpp"

namespace {

const lam::dsl::Program& program() {
  static const lam::dsl::LoadResult loaded = [] {
    lam::dsl::LoadOptions options;
    options.act_path = {std::filesystem::path(LAM_SOURCE_DIR) / "actions", std::filesystem::path(LAM_SOURCE_DIR) / "robots"};
    auto r = lam::dsl::load_source(R"(import "std.act"
scene desk { robot lwr_sdh
  object bottle1 : glass_bottle at (0.45, -0.25)
  object plate1 : plate_white at (0.65, 0.05)
  object box1 : box at (0.45, 0.3)
  object cup1 : yellow_cup at (0.35, 0.05)
  object cup2 : blue_cup at (0.3, -0.15)
  object spoon1 : black_spoon at (0.25, 0.25) })",
                                   "desk.act", options);
    if (!r.ok()) std::abort();
    return r;
  }();
  return loaded.program;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const lam::dsl::Program& p = program();
  const lam::Scene& scene = p.scenes.at("desk");
  try {
    const lam::compile::Instruction instruction = lam::compile::parse_instruction(text, p.ontology, scene, p.classes);
    lam::compile::SceneFacts facts;
    for (const lam::SceneObject& o : scene.objects) {
      facts.classes[o.name] = o.cls;
      if (o.name != "table") facts.rests_on[o.name] = "table";
    }
    const auto bound = lam::compile::bind_instruction(instruction, p.ontology, facts);
    const lam::compile::AdtDatabase empty;
    for (std::size_t k = 0; k < bound.size(); ++k) {
      const lam::ActionDef& a = *p.ontology.find(instruction.actions[k].action);
      const auto c = lam::compile::compile_action(a, a.id + "_compiled", bound[k], {}, empty, p.classes);
      if (lam::compile::action_text(c, empty).empty()) std::abort();
    }
  } catch (const lam::compile::InstructionError& e) {
    if (e.offset() > text.size() || e.word() < 0) std::abort();
  } catch (const lam::compile::BindingError&) {
  }
  return 0;
}
