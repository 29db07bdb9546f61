// lamrun learn REC... --name ID: an action learned from recordings (docs/learning.md).

#include <algorithm>
#include <cctype>
#include <fstream>
#include <iostream>

#include <fmt/format.h>

#include "bag_recording.hpp"
#include "commands.hpp"
#include "lam/learning/action_writer.hpp"
#include "lam/learning/combination.hpp"
#include "lam/learning/evaluation.hpp"
#include "lam/learning/library_match.hpp"
#include "lam/learning/plots.hpp"

namespace lam::tools {

namespace {

bool identifier(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  return std::all_of(s.begin(), s.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
}

std::string percent(double share) { return fmt::format("{:.0f} %", share * 100); }

}  // namespace

int learn(const LearnOptions& o, const CommonOptions& options) {
  using namespace lam::learning;
  if (!identifier(o.name)) {
    std::cerr << fmt::format("lamrun learn: --name '{}' is not an action id (letters, digits and _, not starting "
                             "with a digit)\n", o.name);
    return 2;
  }
  if (!o.truth.empty() && o.truth.size() != o.recordings.size()) {
    std::cerr << fmt::format("lamrun learn: {} recordings but {} --truth files: give one per recording, in order\n",
                             o.recordings.size(), o.truth.size());
    return 2;
  }
  PluginRegistry plugins;
  plugins.load_from(PluginRegistry::search_path(options.plugin_path));
  const dsl::LoadOptions load = load_options(options, true, plugins);
  const dsl::LoadResult library = dsl::load_files({}, load);
  if (!library.ok()) {
    std::cerr << "lamrun learn: the action library (std.act) has errors\n";
    return 2;
  }
  if (o.topics && !std::filesystem::exists(*o.topics)) {
    std::cerr << fmt::format("lamrun learn: --topics {}: no such file\n", o.topics->string());
    return 2;
  }
  if (!o.compare.empty() && !library.program.ontology.find(o.compare)) {
    std::cerr << fmt::format("lamrun learn: --compare {}: the library has no such action\n", o.compare);
    return 2;
  }
  if (library.program.ontology.find(o.name)) {
    std::cerr << fmt::format("lamrun learn: '{}' is already an action of the library; name the learned one "
                             "otherwise (e.g. --name learned_{})\n", o.name, o.name);
    return 2;
  }

  // The grasp types of every robot the library declares: a preshape is named after the nearest.
  std::vector<GraspPosture> postures;
  for (const auto& [name, robot] : library.program.robots)
    for (const std::string& shape : robot.preshapes()) {
      const std::vector<double> q = robot.preshape(shape);
      postures.push_back({shape, Eigen::Map<const Eigen::VectorXd>(q.data(), static_cast<Eigen::Index>(q.size()))});
    }
  std::vector<Demonstration> demos;
  try {
    for (const std::filesystem::path& path : o.recordings)
      demos.push_back(analyse(path.extension() == ".bag" ? read_bag(path, o.topics) : read_recording(path), {}, postures));
  } catch (const RecordingError& e) {
    std::cerr << "lamrun learn: " << e.what() << "\n";
    return 2;
  }
  std::vector<std::vector<TruePrimitive>> truths;
  try {
    for (const std::filesystem::path& t : o.truth)
      truths.push_back(t.extension() == ".json" ? read_truth(t) : truth_from_trace(t));
  } catch (const std::exception& e) {
    std::cerr << "lamrun learn: --truth " << e.what() << "\n";
    return 2;
  }

  if (!o.plots.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(o.plots, ec);
    for (std::size_t i = 0; i < demos.size(); ++i) {
      for (const auto& [name, svg] : {std::pair{"segmentation", segmentation_svg(demos[i])}, std::pair{"measures", measures_svg(demos[i])}}) {
        const std::filesystem::path file = o.plots / fmt::format("{}_{}.svg", name, i + 1);
        std::ofstream(file) << svg;
        if (!std::filesystem::exists(file)) {
          std::cerr << fmt::format("lamrun learn: cannot write {}\n", file.string());
          return 2;
        }
      }
    }
  }
  const CombinedAction action = combine(demos);
  std::ostream& out = std::cout;
  for (std::size_t i = 0; i < demos.size(); ++i) {
    const Demonstration& d = demos[i];
    if (o.quiet) break;
    out << fmt::format("recording {}: {} ({:.1f} s){}\n", i + 1, d.path.string(), d.duration,
                       action.used[i] ? "" : " — left out of the vote: its SEC or roles differ");
    std::string roles;
    for (const auto& [role, object] : d.roles.objects) roles += fmt::format("{}{} = {}", roles.empty() ? "" : ", ", role_name(role), object);
    out << "  roles:      " << roles << "\n  SEC:\n";
    std::string sec = to_string(d.sec);
    for (std::size_t at = 0; at < sec.size();) {
      const std::size_t nl = sec.find('\n', at);
      out << "    " << sec.substr(at, nl == std::string::npos ? std::string::npos : nl - at) << "\n";
      if (nl == std::string::npos) break;
      at = nl + 1;
    }
    out << "  primitives (column: found):\n";
    for (const std::string& line : primitive_lines(d)) out << "    " << line << "\n";
    if (!truths.empty()) {
      const Evaluation e = evaluate(truths[i], d.primitives, &d.roles);
      out << fmt::format("  accuracy {} ({} of {} true primitives found), precision {} ({} of {} found are true)\n",
                         percent(e.accuracy()), e.correct, e.truth, percent(e.precision()), e.correct, e.found);
    }
  }
  if (!o.quiet) {
    out << fmt::format("\nvote (thesis Table 3.3): per column, how often each recording has a primitive\n");
    for (const Vote& v : action.votes) {
      std::string counts;
      for (int c : v.counts) counts += fmt::format(" {:>2}", c);
      out << fmt::format("  {:>2}  {:<28}{}   {}\n", v.column, v.kind, counts,
                         v.kept ? fmt::format("kept{}", v.kept > 1 ? fmt::format(" ×{}", v.kept) : "") : "dropped");
    }
    for (const std::string& note : action.notes) out << "note: " << note << "\n";
    std::string same;
    const std::vector<const ActionDef*> matching = matching_actions(library.program.ontology, action.roles, action.sec);
    for (const ActionDef* a : matching) same += (same.empty() ? "" : ", ") + a->id;
    out << (same.empty() ? "\nits SEC is that of no library action\n" : "\nits SEC is that of the library's " + same + "\n");
    // The learned primitives beside a library action's (thesis Figure 3.19 against Figure 2.2).
    const ActionDef* compared = !o.compare.empty() ? library.program.ontology.find(o.compare)
                                : matching.empty() ? nullptr : matching.front();
    if (compared) {
      const auto listed = [](const std::vector<std::string>& kinds) {
        std::string s;
        for (const std::string& k : kinds) s += (s.empty() ? "" : ", ") + k;
        return s.empty() ? std::string("-") : s;
      };
      const std::vector<ColumnComparison> rows = compare_primitives(*compared, action.columns);
      const bool all = std::all_of(rows.begin(), rows.end(), [](const ColumnComparison& r) { return r.same; });
      out << fmt::format("primitives against {}'s: {}\n", compared->id, all ? "the same in every column" : "they differ");
      for (const ColumnComparison& r : rows)
        out << (r.same ? fmt::format("  {:>2}  same       {}\n", r.column, listed(r.learned))
                         : fmt::format("  {:>2}  learned    {}\n      {:<10} {}\n", r.column, listed(r.learned),
                                       compared->id, listed(r.library)));
    }
  }

  // Every change of column needs a primitive (docs/dsl.md); one no recording shows a motion for
  // is a relation that changed by itself, or flickered longer than the debounce.
  for (std::size_t c = 0; c < action.columns.size(); ++c)
    if (action.columns[c].empty()) {
      std::cerr << fmt::format("lamrun learn: the change from SEC column {} to {} has no primitive in any recording: a "
                               "relation changed there without the hand moving (a contact flickering, or an object "
                               "settling); no action can be written\n", c + 1, c + 2);
      return 2;
    }
  const std::string text = write_action(o.name, action, demos);
  // What is written must load: lamrun check would say the same.
  const dsl::LoadResult written = dsl::load_source(text, o.output.string(), load);
  if (!written.ok()) {
    std::cerr << "lamrun learn: internal error: the learned action does not load:\n";
    for (const dsl::Diagnostic& d : written.diagnostics) std::cerr << dsl::format(d);
    std::cerr << text;
    return 2;
  }
  std::ofstream file(o.output);
  file << text;
  if (!file.good()) {
    std::cerr << fmt::format("lamrun learn: cannot write {}\n", o.output.string());
    return 2;
  }
  if (!o.quiet)
    out << fmt::format("wrote {}; run it as {}\n", o.output.string(), invocation(o.name, action.roles));
  return 0;
}

}  // namespace lam::tools
