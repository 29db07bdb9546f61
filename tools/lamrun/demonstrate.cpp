// lamrun demonstrate FILE.act [TASK] --operator NAME: the task performed by a simulated human
// operator and recorded (docs/learning.md): recording.csv for lamrun learn, truth.json with the
// primitives the operator meant, and a run's own outputs beside them.

#include <fstream>
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "commands.hpp"
#include "lam/demonstrator/human_operator.hpp"
#include "lam/learning/evaluation.hpp"

namespace lam::tools {

int demonstrate(const std::filesystem::path& file, const std::string& task, const CommonOptions& options,
                const RunOptions& run_options, const DemonstrateOptions& d) {
  const std::optional<demonstrator::OperatorModel> model = demonstrator::operator_model(d.operator_name);
  if (!model) {
    std::cerr << fmt::format("lamrun demonstrate: no operator '{}'; there are kinesthetic and vr\n", d.operator_name);
    return 2;
  }
  std::unique_ptr<demonstrator::HumanOperator> human;
  unsigned seed_used = run_options.seed;
  std::string robot_used;
  bool written = true;
  RunHooks hooks;
  hooks.on_start = [&](const std::string&, const std::string& robot, unsigned seed) {
    seed_used = seed;
    robot_used = robot;
  };
  // In virtual reality the operator's hand is a free-floating one (thesis 3.1.2), a robot declared
  // with `mount = floating`; kinesthetic guidance needs an arm.
  hooks.robot = [&](const dsl::Program& program, const std::string& robot, bool named) {
    if (model->name == "vr" && !named) {
      for (const auto& [name, declared] : program.robots)
        if (declared.floating()) return name;
      throw std::invalid_argument("--operator vr moves a free-floating hand, and no robot is declared with "
                                  "`mount = floating` (docs/robots.md); declare one or name a robot with --robot");
    }
    if (const auto r = program.robots.find(robot); model->name == "kinesthetic" && r != program.robots.end() && r->second.floating())
      throw std::invalid_argument(fmt::format("{} is a free-floating hand (mount = floating): kinesthetic guidance "
                                              "moves a robot's arm; demonstrate with --operator vr or another robot",
                                              robot));
    return robot;
  };
  hooks.performer = [&](PrimitiveFactory robot) {
    // The operator's own randomness: drawn from the run's seed, apart from the world's.
    human = std::make_unique<demonstrator::HumanOperator>(*model, seed_used * 2654435761u + 1u, std::move(robot));
    return human->factory();
  };
  hooks.on_end = [&](const Trace& trace, const TaskResult&, const std::filesystem::path& out) {
    std::ofstream csv(out / "recording.csv");
    trace.write_csv(csv, Trace::Columns::sensors);
    try {
      learning::write_truth(out / "truth.json", learning::truth_of(trace),
                            {{"operator", model->name}, {"robot", robot_used}, {"seed", std::to_string(seed_used)},
                             {"file", file.string()}});
    } catch (const std::exception& e) {
      std::cerr << "lamrun demonstrate: " << e.what() << "\n";
      written = false;
    }
    if (!csv) {
      std::cerr << fmt::format("lamrun demonstrate: {} cannot be written\n", (out / "recording.csv").string());
      written = false;
    }
    if (!options.quiet)
      std::cout << fmt::format("\nRecorded by the {} operator: {} (learn from it: lamrun learn {} --truth {} --name ID)\n",
                               model->name, (out / "recording.csv").string(), (out / "recording.csv").string(),
                               (out / "truth.json").string());
  };
  const int status = run(file, task, options, run_options, hooks);
  return written ? status : 2;
}

}  // namespace lam::tools
