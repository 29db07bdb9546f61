// lamrun bench FILE.act [CAMPAIGN] (docs/campaigns.md): every case of a campaign × its trials,
// each trial a fresh scene drawn from the campaign's seed, written as a .act file and run by a
// lamrun process of its own (a crash loses one trial, not the campaign), -j at a time; then the
// results, the summary and the affordance table.

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <ctime>
#include <fstream>
#include <iostream>
#include <map>
#include <regex>
#include <set>
#include <thread>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "xml_escape.hpp"
#include "lam/core/campaign.hpp"
#include "lam/core/did_you_mean.hpp"

namespace lam::tools {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::atomic<bool> g_bench_stop{false};
void on_bench_interrupt(int) { g_bench_stop = true; }

struct TrialRun {
  Trial trial;
  fs::path dir;
  pid_t pid = 0;
  Clock::time_point started;
  std::string outcome = "not_run";  ///< success, failure, error, crash, timeout, interrupted, not_run
  std::string cause;
  double sim_time = 0.0, wall_time = 0.0;
};

/// A trial's process: lamrun on its .act file, output to its directory, its log beside it.
pid_t start(const TrialRun& t, const CommonOptions& options, const RunOptions& run_options) {
  std::vector<std::string> args{"lamrun", "--quiet", "--out", t.dir.string(), "--backend", run_options.backend};
  for (const fs::path& p : options.plugin_path) args.insert(args.end(), {"--plugin-path", p.string()});
  for (const fs::path& p : options.act_path) args.insert(args.end(), {"--act-path", p.string()});
  args.push_back((t.dir / "trial.act").string());
  const pid_t pid = ::fork();
  if (pid != 0) return pid;
  // The child: its own log, default signals, then lamrun.
  const std::string log = (t.dir / "log.txt").string();
  FILE* f = std::freopen(log.c_str(), "w", stdout);
  if (f) ::dup2(::fileno(stdout), STDERR_FILENO);
  std::signal(SIGINT, SIG_IGN);  // Ctrl-C reaches the whole group: the parent decides
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  ::execv("/proc/self/exe", argv.data());
  std::perror("lamrun bench: cannot start a trial");
  ::_exit(127);
}

/// What a finished trial's report says, or why there is none: its process ended with `code`, or
/// was killed by `signal`.
void finish(TrialRun& t, int code, int signal) {
  if (t.outcome == "timeout" || t.outcome == "interrupted") return;
  if (signal != 0) {
    t.outcome = "crash";
    t.cause = fmt::format("the trial's process was killed by signal {} ({})", signal, strsignal(signal));
    return;
  }
  std::ifstream in(t.dir / "report.json");
  const nlohmann::json report = in ? nlohmann::json::parse(in, nullptr, false) : nlohmann::json();
  if ((code == 0 || code == 1) && report.is_object()) {
    t.outcome = report.value("outcome", "failure");
    t.cause = report["reason"].is_string() ? report["reason"].get<std::string>() : "";
    t.sim_time = report.value("sim_time", 0.0);
    return;
  }
  // No report: the trial could not be set up. Its log's first error (else its last line) says why.
  t.outcome = "error";
  std::ifstream log(t.dir / "log.txt");
  std::string line, last, first_error;
  while (std::getline(log, line)) {
    if (!line.empty()) last = line;
    if (first_error.empty() && line.find(": error: ") != std::string::npos) first_error = line;
  }
  if (!first_error.empty()) last = first_error;
  t.cause = last.empty() ? fmt::format("lamrun exited with {}", code) : last;
}

/// A cause with its numbers taken out, so that the same failure groups across trials.
std::string cause_kind(const std::string& cause) {
  static const std::regex numbers(R"([-+]?[0-9]+(\.[0-9]+)?)");
  return std::regex_replace(cause, numbers, "#");
}

nlohmann::json results_json(const Campaign& c, const std::string& robot, const std::vector<TrialRun>& runs, double wall) {
  nlohmann::json trials = nlohmann::json::array(), cases = nlohmann::json::array();
  std::vector<int> done(c.cases.size(), 0), successes(c.cases.size(), 0);
  for (const TrialRun& t : runs) {
    const CampaignCase& k = c.cases[t.trial.case_index];
    nlohmann::json objects = nlohmann::json::object();
    for (const CaseObject& o : k.objects)
      if (!o.role.empty()) objects[o.role] = o.cls;
    for (const std::string& r : k.table_roles) objects[r] = "table";
    trials.push_back({{"case", t.trial.case_index + 1},
                      {"trial", t.trial.trial},
                      {"seed", t.trial.seed},
                      {"objects", objects},
                      {"outcome", t.outcome},
                      {"cause", t.cause.empty() ? nlohmann::json(nullptr) : nlohmann::json(t.cause)},
                      {"sim_time", t.sim_time},
                      {"wall_time", t.wall_time},
                      {"dir", fs::relative(t.dir, t.dir.parent_path().parent_path()).string()}});
    if (t.outcome != "not_run" && t.outcome != "interrupted") ++done[t.trial.case_index];
    if (t.outcome == "success") ++successes[t.trial.case_index];
  }
  int agree = 0, compared = 0;
  for (std::size_t i = 0; i < c.cases.size(); ++i) {
    const CampaignCase& k = c.cases[i];
    nlohmann::json objects = nlohmann::json::object();
    for (const CaseObject& o : k.objects)
      if (!o.role.empty()) objects[o.role] = o.cls;
    nlohmann::json entry{{"case", i + 1}, {"label", k.label}, {"action", k.action}, {"objects", objects},
                         {"trials", done[i]}, {"successes", successes[i]}};
    if (k.expected) {
      entry["expected"] = *k.expected;
      entry["expected_of"] = *k.of;
      // A case affords the action when most of its trials succeed: lam and the reference agree
      // when both say the same.
      if (done[i] > 0) {
        ++compared;
        agree += (2 * successes[i] > done[i]) == (2 * *k.expected > *k.of);
      }
    }
    cases.push_back(entry);
  }
  nlohmann::json out{{"campaign", c.name}, {"robot", robot}, {"seed", c.seed}, {"wall_time", wall},
                     {"trials", trials}, {"cases", cases}};
  if (c.retries) out["retries"] = *c.retries;
  if (compared > 0) out["agreement"] = {{"agree", agree}, {"cases", compared}};
  return out;
}

std::string csv_cell(std::string s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  for (std::size_t p = s.find('"'); p != std::string::npos; p = s.find('"', p + 2)) s.insert(p, "\"");
  return "\"" + s + "\"";
}

void write_csv(const fs::path& file, const Campaign& c, const std::vector<TrialRun>& runs) {
  std::ofstream out(file);
  out << "case,action,trial,seed,outcome,cause,sim_time,wall_time\n";
  for (const TrialRun& t : runs)
    out << fmt::format("{},{},{},{},{},{},{:.3f},{:.3f}\n", t.trial.case_index + 1, c.cases[t.trial.case_index].action,
                       t.trial.trial, t.trial.seed, t.outcome, csv_cell(t.cause), t.sim_time, t.wall_time);
}

/// Per class, action and role: successes over trials, and the failures grouped by cause; a cause
/// is systematic when it ended most of a case's trials, random otherwise.
nlohmann::json affordances_json(const Campaign& c, const std::vector<TrialRun>& runs) {
  struct Tally {
    int trials = 0, successes = 0;
    std::map<std::string, int> causes;
  };
  std::map<std::tuple<std::string, std::string, std::string>, Tally> table;
  std::map<std::size_t, std::map<std::string, int>> case_causes;
  std::map<std::size_t, int> case_trials;
  for (const TrialRun& t : runs) {
    if (t.outcome == "not_run" || t.outcome == "interrupted") continue;
    ++case_trials[t.trial.case_index];
    if (t.outcome != "success") ++case_causes[t.trial.case_index][cause_kind(t.cause)];
  }
  nlohmann::json out = nlohmann::json::array();
  for (const TrialRun& t : runs) {
    if (t.outcome == "not_run" || t.outcome == "interrupted") continue;
    const CampaignCase& k = c.cases[t.trial.case_index];
    for (const CaseObject& o : k.objects) {
      Tally& tally = table[{o.cls, k.action, o.role.empty() ? "(placed under)" : o.role}];
      ++tally.trials;
      if (t.outcome == "success") ++tally.successes;
      else ++tally.causes[cause_kind(t.cause)];
    }
  }
  std::map<std::string, bool> systematic;
  for (const auto& [k, causes] : case_causes)
    for (const auto& [cause, n] : causes)
      if (2 * n > case_trials[k]) systematic[cause] = true;
  for (const auto& [key, tally] : table) {
    const auto& [cls, action, role] = key;
    nlohmann::json failures = nlohmann::json::array();
    for (const auto& [cause, n] : tally.causes)
      failures.push_back({{"cause", cause}, {"trials", n}, {"kind", systematic.count(cause) ? "systematic" : "random"}});
    out.push_back({{"class", cls}, {"action", action}, {"role", role}, {"trials", tally.trials},
                   {"successes", tally.successes}, {"failures", failures}});
  }
  return out;
}

void write_markdown(const fs::path& dir, const nlohmann::json& results, const nlohmann::json& affordances) {
  std::ofstream s(dir / "summary.md");
  const int recoveries = results.contains("retries") ? results["retries"].get<int>() : -1;
  const std::string retries = recoveries == 0  ? ", without recoveries (retries = 0)"
                              : recoveries > 0 ? fmt::format(", up to {} recoveries a trial", recoveries)
                                               : "";
  s << fmt::format("# Campaign {} on {}\n\nSeed {}{}, {:.1f} s wall.\n\n", results["campaign"].get<std::string>(),
                   results["robot"].get<std::string>(), results["seed"].get<unsigned>(), retries,
                   results["wall_time"].get<double>());
  s << "| # | case | successes | expected |\n|---|---|---|---|\n";
  for (const auto& k : results["cases"])
    s << fmt::format("| {} | `{}` | {} of {} | {} |\n", k["case"].get<int>(), k["label"].get<std::string>(),
                     k["successes"].get<int>(), k["trials"].get<int>(),
                     k.contains("expected") ? fmt::format("{} of {}", k["expected"].get<int>(), k["expected_of"].get<int>()) : "");
  if (results.contains("agreement"))
    s << fmt::format("\nAgreement with the reference (a case affords its action when most trials succeed): {} of {} cases.\n",
                     results["agreement"]["agree"].get<int>(), results["agreement"]["cases"].get<int>());
  s << "\n## Failures\n\n";
  for (const auto& t : results["trials"])
    if (t["outcome"] != "success")
      s << fmt::format("- case {} trial {} ([replay]({}/replay.html)): {} — {}\n", t["case"].get<int>(), t["trial"].get<int>(),
                       t["dir"].get<std::string>(), t["outcome"].get<std::string>(),
                       t["cause"].is_string() ? t["cause"].get<std::string>() : "");
  // Every trial, with its replay: watching a run is the quickest way to see why it went as it did.
  s << "\n## Trials\n\n| case | trial | seed | outcome | sim time | replay |\n|---|---|---|---|---|---|\n";
  for (const auto& t : results["trials"])
    s << fmt::format("| {} | {} | {} | {} | {:.1f} s | [{}]({}/replay.html) |\n", t["case"].get<int>(), t["trial"].get<int>(),
                     t["seed"].get<unsigned>(), t["outcome"].get<std::string>(), t["sim_time"].get<double>(),
                     t["dir"].get<std::string>(), t["dir"].get<std::string>());
  std::ofstream a(dir / "affordances.md");
  a << "# Affordances\n\nPer class, action and role: successes of trials; failures by cause (systematic: the "
       "cause ended most trials of a case).\n\n| class | action | role | successes | failures |\n|---|---|---|---|---|\n";
  for (const auto& e : affordances) {
    std::string failures;
    for (const auto& f : e["failures"])
      failures += fmt::format("{}{} × {} ({})", failures.empty() ? "" : "; ", f["trials"].get<int>(),
                              f["cause"].get<std::string>(), f["kind"].get<std::string>());
    a << fmt::format("| {} | {} | {} | {} of {} | {} |\n", e["class"].get<std::string>(), e["action"].get<std::string>(),
                     e["role"].get<std::string>(), e["successes"].get<int>(), e["trials"].get<int>(), failures);
  }
}

/// The trials a Slurm job array ran (lamrun bench --slurm), from the exit code each left beside
/// its outputs: 124 the time limit (timeout(1)), above 128 a signal, else the run's own.
void read_exit_codes(std::vector<TrialRun>& runs) {
  for (TrialRun& t : runs) {
    std::ifstream in(t.dir / "exit_code");
    int code = -1;
    if (!(in >> code)) continue;  // not run (yet)
    if (std::ifstream w(t.dir / "wall_time"); w) w >> t.wall_time;
    if (code == 124) {
      t.outcome = "timeout";
      t.cause = "the trial took longer than its time limit and was stopped";
    } else {
      t.outcome = "failure";  // replaced by what its report says
      finish(t, code > 128 ? -1 : code, code > 128 ? code - 128 : 0);
    }
  }
}

/// What a finished trial leaves beside its outputs, as a Slurm task does (slurm_script): its exit
/// code (124: stopped at its time limit; 128 + N: killed by signal N) and wall time, so that
/// --merge can write a local campaign's outputs again from its directory.
void leave_exit_code(const TrialRun& t, int code) {
  std::ofstream(t.dir / "exit_code") << code << "\n";
  std::ofstream(t.dir / "wall_time") << t.wall_time << "\n";
}

/// The job array's script: chunk i runs the trials (i-1)·N+1 … i·N of trials.txt, each in a lamrun
/// process of its own under timeout(1), and leaves its exit code and wall time beside its outputs.
std::string slurm_script(const Campaign& c, const fs::path& out, std::size_t trials, int chunk, double timeout,
                         const std::string& lamrun, const std::vector<std::string>& args) {
  const std::size_t tasks = (trials + chunk - 1) / chunk;
  std::string quoted;
  for (const std::string& a : args) quoted += " '" + a + "'";
  return fmt::format(R"sh(#!/bin/sh
#SBATCH --job-name=lam-{name}
#SBATCH --array=1-{tasks}
#SBATCH --output={out}/slurm/chunk-%a.log
# Written by lamrun bench --slurm (docs/campaigns.md): campaign {name}, {trials} trials, {chunk} a task.
first=$(( (SLURM_ARRAY_TASK_ID - 1) * {chunk} + 1 ))
last=$(( SLURM_ARRAY_TASK_ID * {chunk} ))
sed -n "${{first}},${{last}}p" '{out}/slurm/trials.txt' | while read -r dir; do
  start=$(date +%s.%N)
  timeout -k 10 {timeout} '{lamrun}' --quiet --out "$dir"{args} "$dir/trial.act" > "$dir/log.txt" 2>&1
  echo $? > "$dir/exit_code"
  awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN {{ print b - a }}' > "$dir/wall_time"
done
)sh",
                     fmt::arg("name", c.name), fmt::arg("tasks", tasks), fmt::arg("out", out.string()),
                     fmt::arg("trials", trials), fmt::arg("chunk", chunk), fmt::arg("timeout", static_cast<long>(timeout)),
                     fmt::arg("lamrun", lamrun), fmt::arg("args", quoted));
}

/// summary.svg: per case a bar of lam's success rate (blue) over one of the reference's (grey),
/// with the counts; ids `case_N` and `expected_N` for scripts.
std::string summary_svg(const nlohmann::json& results) {
  constexpr int kLabel = 430, kBar = 300, kRow = 34, kTop = 40;
  const auto& cases = results["cases"];
  const int height = kTop + kRow * static_cast<int>(cases.size()) + 30;
  std::string svg = fmt::format(R"(<svg xmlns="http://www.w3.org/2000/svg" width="{}" height="{}" font-family="sans-serif" font-size="12">)"
                                "\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
                                R"(<text x="8" y="20" font-size="14" font-weight="bold">{} on {}: successes of trials (blue), beside the reference (grey)</text>)"
                                "\n",
                                kLabel + kBar + 120, height, xml_escape(results["campaign"].get<std::string>()),
                                xml_escape(results["robot"].get<std::string>()));
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const auto& k = cases[i];
    const int y = kTop + kRow * static_cast<int>(i);
    const int n = k["trials"].get<int>(), s = k["successes"].get<int>();
    const double rate = n > 0 ? static_cast<double>(s) / n : 0.0;
    svg += fmt::format(R"(<text x="8" y="{}">{}</text>)" "\n", y + 13, xml_escape(k["label"].get<std::string>().substr(0, 64)));
    svg += fmt::format(R"(<rect x="{}" y="{}" width="{}" height="12" fill="#eef0f3"/>)" "\n", kLabel, y + 2, kBar);
    svg += fmt::format(R"(<rect id="case_{}" x="{}" y="{}" width="{:.1f}" height="12" fill="#1f5fbf"><title>{} of {}</title></rect>)" "\n",
                       i + 1, kLabel, y + 2, kBar * rate, s, n);
    std::string counts = fmt::format("{} of {}", s, n);
    if (k.contains("expected")) {
      const int e = k["expected"].get<int>(), m = k["expected_of"].get<int>();
      svg += fmt::format(R"(<rect id="expected_{}" x="{}" y="{}" width="{:.1f}" height="8" fill="#9aa1ae"><title>reference: {} of {}</title></rect>)" "\n",
                         i + 1, kLabel, y + 16, kBar * static_cast<double>(e) / m, e, m);
      counts += fmt::format(" (ref. {} of {})", e, m);
    }
    svg += fmt::format(R"(<text x="{}" y="{}">{}</text>)" "\n", kLabel + kBar + 8, y + 13, counts);
  }
  return svg + "</svg>\n";
}

}  // namespace

int bench(const fs::path& file_arg, const CommonOptions& options_arg, const RunOptions& run_options_arg,
          const BenchOptions& bench_options_arg) {
  fs::path file = file_arg;
  CommonOptions options = options_arg;
  RunOptions run_options = run_options_arg;
  BenchOptions bench_options = bench_options_arg;
  const bool merging = !bench_options.merge.empty();
  if (merging) {
    // What the campaign was: from the directory it wrote; the trials are drawn again, the same.
    std::ifstream in(fs::path(bench_options.merge) / "bench.json");
    const nlohmann::json b = in ? nlohmann::json::parse(in, nullptr, false) : nlohmann::json();
    if (!b.is_object()) {
      std::cerr << fmt::format("lamrun bench --merge: {} has no bench.json (is it a campaign's output?)\n", bench_options.merge);
      return 2;
    }
    file = b.value("file", "");
    bench_options.campaign = b.value("campaign", "");
    bench_options.trials = b.value("trials", 0);
    bench_options.seed = b.value("seed", 1u);
    if (b.contains("retries") && b["retries"].is_number_integer()) bench_options.retries = b["retries"].get<int>();
    options.robot = b.value("robot", "");
    run_options.backend = b.value("backend", "ode");
    run_options.out = bench_options.merge;
  }
  PluginRegistry registry;
  registry.load_from(PluginRegistry::search_path(options.plugin_path));
  const std::optional<dsl::LoadResult> loaded = load_to_run(file, options, registry);
  if (!loaded) return 2;
  const dsl::Program& program = loaded->program;
  const Campaign* found = nullptr;
  if (!bench_options.campaign.empty()) {
    found = program.find_campaign(bench_options.campaign);
    if (!found) {
      std::vector<std::string> names;
      for (const Campaign& c : program.campaigns) names.push_back(c.name);
      std::cerr << fmt::format("lamrun bench: {} has no campaign '{}'{}\n", file.string(), bench_options.campaign,
                               did_you_mean(bench_options.campaign, names));
      return 2;
    }
  } else if (program.campaigns.size() == 1) {
    found = &program.campaigns.front();
  } else if (program.campaigns.empty()) {
    std::cerr << fmt::format("lamrun bench: {} has no campaign; write one (campaign NAME {{ ... }}, docs/campaigns.md)\n",
                             file.string());
    return 2;
  } else {
    std::cerr << fmt::format("lamrun bench: {} has {} campaigns; name the one to run: lamrun bench {} CAMPAIGN\n",
                             file.string(), program.campaigns.size(), file.string());
    return 2;
  }
  Campaign campaign = *found;
  if (bench_options.trials > 0) campaign.trials = bench_options.trials;
  if (bench_options.seed) campaign.seed = *bench_options.seed;
  if (bench_options.retries) campaign.retries = *bench_options.retries;
  const std::string robot = !options.robot.empty() ? options.robot : campaign.robot.value_or("");
  if (robot.empty() || !program.robots.count(robot)) {
    std::cerr << (robot.empty() ? fmt::format("lamrun bench: campaign {} names no robot; add `robot NAME` or pass --robot NAME\n", campaign.name)
                                : fmt::format("lamrun bench: no robot '{}' is declared\n", robot));
    return 2;
  }
  const fs::path out = !run_options.out.empty() ? fs::path(run_options.out)
                                                : fs::path("lam-out") / ("bench-" + campaign.name + "-" + timestamp());
  std::error_code ec;
  fs::create_directories(out / "trials", ec);
  if (!merging)
    std::ofstream(out / "bench.json") << nlohmann::json{{"file", fs::absolute(file).lexically_normal().string()},
                                                        {"campaign", campaign.name}, {"trials", campaign.trials},
                                                        {"seed", campaign.seed}, {"robot", robot},
                                                        {"backend", run_options.backend},
                                                        {"retries", campaign.retries ? nlohmann::json(*campaign.retries)
                                                                                     : nlohmann::json()}}.dump(2)
                                      << "\n";
  if (ec) {
    std::cerr << fmt::format("lamrun bench: cannot create {}: {}\n", out.string(), ec.message());
    return 2;
  }
  // Every trial drawn and written first: a bad region is reported before anything runs.
  std::vector<TrialRun> runs;
  const std::string import_path = fs::absolute(file).lexically_normal().string();
  for (std::size_t k = 0; k < campaign.cases.size(); ++k) {
    for (int t = 1; t <= campaign.trials; ++t) {
      TrialRun run;
      try {
        run.trial = draw_trial(campaign, k, t, program.classes, program.robots.at(robot));
      } catch (const std::invalid_argument& e) {
        std::cerr << "lamrun bench: " << e.what() << "\n";
        return 2;
      }
      run.dir = out / "trials" / fmt::format("c{:02}-t{:03}", k + 1, t);
      if (!merging) {
        fs::create_directories(run.dir, ec);
        std::ofstream(run.dir / "trial.act") << trial_act(run.trial, campaign, import_path, robot);
      }
      runs.push_back(std::move(run));
    }
  }

  const auto wall_start = Clock::now();
  if (merging) {
    read_exit_codes(runs);
  } else if (bench_options.slurm) {
    // The same trials as a Slurm job array; sbatch --wait returns when every task has ended.
    fs::create_directories(out / "slurm", ec);
    std::ofstream list(out / "slurm" / "trials.txt");
    for (const TrialRun& t : runs) list << fs::absolute(t.dir).string() << "\n";
    list.close();
    std::vector<std::string> args{"--backend", run_options.backend};
    for (const fs::path& p : options.plugin_path) args.insert(args.end(), {"--plugin-path", fs::absolute(p).string()});
    for (const fs::path& p : options.act_path) args.insert(args.end(), {"--act-path", fs::absolute(p).string()});
    const int chunk = bench_options.chunk > 0 ? bench_options.chunk : 10;
    std::ofstream(out / "slurm" / "job.sh")
        << slurm_script(campaign, fs::absolute(out), runs.size(), chunk, bench_options.trial_timeout,
                        fs::read_symlink("/proc/self/exe").string(), args);
    const std::string command =
        fmt::format("sbatch --parsable --wait{} '{}' 2>&1", bench_options.partition.empty() ? "" : " --partition=" + bench_options.partition,
                    (fs::absolute(out) / "slurm" / "job.sh").string());
    if (!options.quiet)
      std::cout << fmt::format("lamrun bench: submitting {} trials as a Slurm job array of {} tasks ({})", runs.size(),
                               (runs.size() + chunk - 1) / chunk, (out / "slurm" / "job.sh").string())
                << std::endl;
    FILE* pipe = ::popen(command.c_str(), "r");
    std::string said;
    char buf[512];
    while (pipe && std::fgets(buf, sizeof buf, pipe)) said += buf;
    const int rc = pipe ? ::pclose(pipe) : -1;
    read_exit_codes(runs);
    if (rc != 0 && std::none_of(runs.begin(), runs.end(), [](const TrialRun& t) { return t.outcome != "not_run"; })) {
      std::cerr << fmt::format("lamrun bench: sbatch failed: {}", said.empty() ? "(no message)\n" : said);
      return 2;
    }
  }
  const int jobs = bench_options.jobs > 0 ? bench_options.jobs : std::max(1u, std::thread::hardware_concurrency());
  const bool tty = ::isatty(STDOUT_FILENO) != 0;
  g_bench_stop = false;
  std::signal(SIGINT, on_bench_interrupt);
  std::size_t next = 0, finished = 0;
  int successes = 0;
  for (const TrialRun& t : runs) {  // what a Slurm job or a merge already has
    finished += t.outcome != "not_run";
    successes += t.outcome == "success";
  }
  std::map<pid_t, std::size_t> running;
  auto progress = [&] {
    if (options.quiet) return;
    const double wall = std::chrono::duration<double>(Clock::now() - wall_start).count();
    const double rate = wall > 0 ? finished / wall : 0.0;
    const double eta = rate > 0 ? (runs.size() - finished) / rate : -1;
    if (run_options.json) {
      nlohmann::json j{{"event", "progress"}, {"done", finished}, {"total", runs.size()}, {"successes", successes},
                       {"trials_per_s", rate}};
      if (eta >= 0) j["eta_s"] = eta;
      std::cout << j.dump() << std::endl;
      return;
    }
    const std::string line = fmt::format("[{}/{}] {} succeeded  {:.2f} trials/s  ETA {}", finished, runs.size(), successes, rate,
                                         eta >= 0 ? fmt::format("{:.0f} s", std::ceil(eta)) : std::string("?"));
    std::cout << (tty ? "\r\033[K" + line : line + "\n") << std::flush;
  };
  if (merging || bench_options.slurm) next = runs.size();  // nothing to start here
  else progress();
  while ((next < runs.size() && !g_bench_stop) || !running.empty()) {
    while (!g_bench_stop && next < runs.size() && static_cast<int>(running.size()) < jobs) {
      TrialRun& t = runs[next];
      t.started = Clock::now();
      t.pid = start(t, options, run_options);
      if (t.pid < 0) {
        t.outcome = "error";
        t.cause = "could not start a process for the trial";
        ++finished;
      } else {
        running[t.pid] = next;
      }
      ++next;
    }
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, WNOHANG);
    if (pid > 0 && running.count(pid)) {
      TrialRun& t = runs[running.at(pid)];
      running.erase(pid);
      t.wall_time = std::chrono::duration<double>(Clock::now() - t.started).count();
      finish(t, WIFEXITED(status) ? WEXITSTATUS(status) : -1, WIFSIGNALED(status) ? WTERMSIG(status) : 0);
      if (t.outcome != "interrupted")
        leave_exit_code(t, t.outcome == "timeout"   ? 124
                           : WIFSIGNALED(status) ? 128 + WTERMSIG(status)
                                                 : WEXITSTATUS(status));
      ++finished;
      successes += t.outcome == "success";
      progress();
      continue;
    }
    // A trial past its time limit is killed and recorded as such; Ctrl-C ends them all.
    for (const auto& [p, i] : running) {
      TrialRun& t = runs[i];
      const double age = std::chrono::duration<double>(Clock::now() - t.started).count();
      if (g_bench_stop && t.outcome == "not_run") {
        t.outcome = "interrupted";
        t.cause = "the campaign was interrupted";
        ::kill(p, SIGKILL);
      } else if (age > bench_options.trial_timeout && t.outcome != "timeout") {
        t.outcome = "timeout";
        t.cause = fmt::format("the trial took longer than {:.0f} s of wall time and was stopped", bench_options.trial_timeout);
        ::kill(p, SIGKILL);
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  std::signal(SIGINT, SIG_DFL);
  const double wall = std::chrono::duration<double>(Clock::now() - wall_start).count();
  if (tty && !options.quiet && !run_options.json) std::cout << "\n";

  const nlohmann::json results = results_json(campaign, robot, runs, wall);
  const nlohmann::json affordances = affordances_json(campaign, runs);
  std::ofstream(out / "results.json") << results.dump(2) << "\n";
  write_csv(out / "results.csv", campaign, runs);
  std::ofstream(out / "affordances.json") << affordances.dump(2) << "\n";
  write_markdown(out, results, affordances);
  std::ofstream(out / "summary.svg") << summary_svg(results);
  // With --json, stdout holds only JSON lines: the result last, the summary on stderr.
  if (!options.quiet)
    (run_options.json ? std::cerr : std::cout)
        << fmt::format("\n{}: {} of {} trials succeeded in {:.1f} s{}. Output: {}\n", campaign.name, successes,
                       runs.size(), wall, g_bench_stop ? " (interrupted)" : "", out.string());
  if (run_options.json)
    std::cout << nlohmann::json{{"event", "result"},
                                {"campaign", campaign.name},
                                {"outcome", g_bench_stop ? "interrupted" : "done"},
                                {"successes", successes},
                                {"total", runs.size()},
                                {"outputs", {{"dir", out.string()}, {"results", (out / "results.json").string()},
                                             {"summary", (out / "summary.md").string()}}}}
                     .dump()
              << std::endl;
  return g_bench_stop ? 130 : 0;
}

}  // namespace lam::tools
