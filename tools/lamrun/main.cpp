// lamrun: define, check and run robot manipulation actions (docs/architecture.md).

#include <iostream>

#include <CLI/CLI.hpp>

#include "commands.hpp"

int main(int argc, char** argv) {
  using namespace lam::tools;
  CLI::App app{"lamrun — define, check and run robot manipulation actions written in .act files.\n\n"
               "  lamrun FILE.act [TASK]   run a task (the only one in the file, or the one named)\n"
               "  lamrun FILE.act [TASK] --in SCENE   run it in another scene, missing objects replaced (thesis 4.3)\n"
               "  lamrun check FILE...     parse and validate; errors as PATH:LINE:COL: error: ...\n"
               "  lamrun list              the ontology: category tree, actions and aliases\n"
               "  lamrun show ACTION       an action's SEC, roles, primitives and planning operator\n"
               "  lamrun fsm ACTION        the action's Moore machine (--dot for Graphviz)\n"
               "  lamrun plugins           the plugins found, their components, and refusals\n"
               "  lamrun plot RUN_DIR      render a run's plots to PNG (or run with --png)\n"
               "  lamrun view RUN_DIR      serve a run's replay.html on 127.0.0.1 (--live FILE.act: run and watch)\n"
               "  lamrun bench FILE.act    run a campaign's trials in parallel; results, summary, affordances\n"
               "  lamrun demonstrate FILE.act     a simulated human operator performs a task, recorded to learn from\n"
               "  lamrun learn REC... --name ID   learn an action from recordings (demonstrations or runs)\n"
               "  lamrun adt check FILE...        validate action data tables (a run writes one an action in adt/)\n"
               "  lamrun adt list DIR...          the action data tables of a database\n"
               "  lamrun compile \"INSTRUCTION\" --scene FILE.act --adt-db DIR   a new instruction compiled from\n"
               "                                  the ontology and a database of ADTs (--run: and executed)\n"
               "  lamrun plan FILE.act GOAL       the shortest plan from the goal's scene to the goal (thesis 4.2;\n"
               "                                  --run: acted in the simulation, replanned, learned from)\n\n"
               "Exit codes: 0 success, 1 an action failed or a checked file has errors,\n"
               "2 the input or the set-up is wrong.",
               "lamrun"};
  app.set_version_flag("--version", std::string("lamrun ") + LAM_VERSION);
  app.require_subcommand(0, 1);

  CommonOptions common;
  RunOptions run_options;
  // Options shared by several commands; each command gets only those it uses, so that its
  // --help lists what it reads.
  auto add_library = [&](CLI::App& cmd) {
    cmd.add_option("--act-path", common.act_path, "a folder searched for imports and std.act (repeatable)")
        ->type_name("DIR")
        ->expected(1)
        ->allow_extra_args(false)
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
    cmd.add_option("--plugin-path", common.plugin_path, "a folder searched for plugins (repeatable)")
        ->type_name("DIR")
        ->expected(1)
        ->allow_extra_args(false)
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  };
  auto add_quiet = [&](CLI::App& cmd) { cmd.add_flag("-q,--quiet", common.quiet, "print nothing but errors"); };
  auto add_robot = [&](CLI::App& cmd, const char* what) {
    cmd.add_option("--robot", common.robot, what)->type_name("NAME");
  };
  auto add_run = [&](CLI::App& cmd) {
    cmd.add_option("--out", run_options.out, "where a run writes trace.csv and report.json "
                                              "(default lam-out/TASK-TIMESTAMP)")->type_name("DIR");
    cmd.add_option("--seed", run_options.seed, "random seed of a run (default: the scene's seed, else 1)")
        ->type_name("UINT");
    cmd.add_option("--backend", run_options.backend,
                   "the world a run acts in: ode, or kinematic for fast dry runs (default: ode)")
        ->type_name("NAME");
    add_robot(cmd, "the robot a task runs on, whatever the scene names (std.act declares the standard robots: "
                   "docs/robots.md)");
    cmd.add_flag("--json", run_options.json,
                 "JSON lines on stdout: progress, then the result as the last line (the summary goes to stderr)");
  };
  app.add_flag("--png", run_options.png, "also render the plots to timeline.png and trajectory.png");
  ReplaceOptions replace_options;
  app.add_option("--in", replace_options.scene,
                 "run the task in another scene of the files: an object it names that the scene lacks is replaced by "
                 "the present object most likely to afford its roles (thesis 4.3; docs/replacement.md); exit 2 when none "
                 "can")
      ->type_name("SCENE");
  app.add_option("--affordances", replace_options.affordances,
                 "--in: the campaign evidence (affordances.json of lamrun bench; repeatable), instead of the library's "
                 "affordances/ROBOT.json")
      ->type_name("FILE")
      ->expected(1)
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
      ->needs("--in");
  add_library(app);
  add_quiet(app);
  add_run(app);

  std::filesystem::path run_file;
  std::string run_task;
  app.add_option("file", run_file, "the .act file whose task to run")->type_name("FILE.act");
  app.add_option("task", run_task, "the task to run, when the file has several")->type_name("TASK");

  PlanOptions plan_options;
  std::filesystem::path plan_file;
  std::string plan_goal;
  auto* plan_cmd = app.add_subcommand(
      "plan",
      "the shortest plan from a goal's scene, as perception sees it, to the goal: the actions as planning operators "
      "(thesis 4.2; docs/planning.md), printed one numbered invocation a line. Exit 0 a plan (or the goal holds "
      "already), 2 bad input or no plan; with --run, 0 every step succeeded and the goal holds, 1 otherwise");
  plan_cmd->add_option("file", plan_file, "the .act file with the goal block")->required()->type_name("FILE.act");
  plan_cmd->add_option("goal", plan_goal, "the goal: goal NAME in SCENE { touching(a, b) ... }")->required()->type_name("GOAL");
  plan_cmd->add_option("--actions", plan_options.actions, "the actions to plan with, by id (default: every action)")
      ->type_name("ID,...")
      ->delimiter(',');
  plan_cmd->add_option("--max-length", plan_options.max_length, "the longest plan searched for")
      ->capture_default_str()
      ->check(CLI::Range(1, 20));
  plan_cmd->add_option("--pddl", plan_options.pddl,
                       "also write the domain and the problem as PDDL (STRIPS with typing, equality and negative "
                       "preconditions) to DIR/domain.pddl and DIR/problem.pddl, for an external planner")
      ->type_name("DIR");
  plan_cmd->add_option("--affordances", plan_options.affordances,
                       "the campaign evidence typing reads (affordances.json of lamrun bench; repeatable), instead of "
                       "the library's affordances/ROBOT.json: a class that never afforded a role of an action is not bound to it")
      ->type_name("FILE")
      ->expected(1)
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  CLI::Option* plan_run = plan_cmd->add_flag("--run", plan_options.run,
                     "execute the plan in the simulation, a step at a time; after a failed step, put back what the "
                     "hand holds and plan again from the relations perceived, without the transition that failed");
  plan_cmd->add_option("--max-failures", plan_options.max_failures, "--run: failed steps before it gives up")
      ->capture_default_str()
      ->check(CLI::PositiveNumber)
      ->needs(plan_run);
  plan_cmd->add_option("--teacher", plan_options.teacher,
                       "--run: where a step fails or no plan exists, the teacher gives the next step: a FILE's "
                       "invocations in turn (one a line, or an .act file's own task in the goal's scene), or - to ask "
                       "on the terminal")
      ->type_name("FILE|-")
      ->needs(plan_run);
  plan_cmd->add_option("--learn", plan_options.learn,
                       "--run: append the preconditions learned (an action that failed and later succeeded, thesis 4.2) "
                       "to FILE as `pre ACTION { ... }` lines, to import next time")
      ->type_name("FILE")
      ->needs(plan_run);
  plan_cmd->add_option("--out", run_options.out, "--run: where the run's trace.csv, report.json and replay.html go "
                                                 "(default lam-out/plan-GOAL-TIMESTAMP)")
      ->type_name("DIR")
      ->needs(plan_run);
  plan_cmd->add_flag("--png", run_options.png, "--run: also render the plots to PNG")->needs(plan_run);
  plan_cmd->add_option("--backend", run_options.backend, "the world whose perception gives the scene's relations (and that --run acts in) "
                                                         "(default: ode)")->type_name("NAME");
  plan_cmd->add_option("--seed", run_options.seed, "random seed of that world (default: the scene's seed, else 1)")
      ->type_name("UINT");
  add_robot(*plan_cmd, "the robot whose thresholds judge touching (and that acts, with --run), whatever the scene names");

  std::vector<std::filesystem::path> check_files;
  auto* check_cmd = app.add_subcommand("check", "parse and validate .act files; exit 1 on any error");
  check_cmd->add_option("files", check_files, "the files to check")->required()->type_name("FILE");

  std::vector<std::filesystem::path> extra;
  auto* list_cmd = app.add_subcommand("list", "the ontology: category tree, actions and aliases");
  list_cmd->add_option("files", extra, "more .act files whose actions to include")->type_name("FILE");

  std::string action;
  auto* show_cmd = app.add_subcommand("show", "an action's SEC table, roles, primitives and operator");
  show_cmd->add_option("action", action, "an action id or alias")->required()->type_name("ACTION");
  show_cmd->add_option("files", extra, "more .act files whose actions to include")->type_name("FILE");
  bool show_json = false;
  show_cmd->add_flag("--json", show_json, "print the action as one JSON object (id, title, category, roles, sec, primitives)");

  bool dot = false;
  auto* fsm_cmd = app.add_subcommand("fsm", "an action's Moore machine (thesis 2.3.1)");
  fsm_cmd->add_option("action", action, "an action id or alias")->required()->type_name("ACTION");
  fsm_cmd->add_flag("--dot", dot, "print Graphviz dot instead of text");
  fsm_cmd->add_option("files", extra, "more .act files whose actions to include")->type_name("FILE");

  auto* plugins_cmd = app.add_subcommand("plugins", "the plugins found, their components, and refusals");

  std::filesystem::path plot_dir;
  auto* plot_cmd = app.add_subcommand("plot", "render a run directory's plots to PNG (timeline.png, trajectory.png)");
  plot_cmd->add_option("run_dir", plot_dir, "the run's output directory")->required()->type_name("RUN_DIR");
  plot_cmd->add_flag("--png", run_options.png, "PNG, the one format it renders (the default)");

  std::filesystem::path view_target;
  std::string view_task;
  ViewOptions view_options;
  auto* view_cmd = app.add_subcommand(
      "view", "serve a run directory's replay.html on 127.0.0.1, or with --live run a task and watch it as it runs");
  view_cmd->add_option("target", view_target, "the run directory (or, with --live, the .act file to run)")
      ->required()
      ->type_name("RUN_DIR|FILE.act");
  view_cmd->add_option("task", view_task, "with --live: the task to run, when the file has several")->type_name("TASK");
  view_cmd->add_flag("--live", view_options.live, "run the task and stream its state to the page while it runs");
  view_cmd->add_option("--port", view_options.port, "the port to listen on (default: a free one)")
      ->check(CLI::Range(0, 65535));
  view_cmd->add_option("--speed", view_options.speed,
                       "with --live: simulated seconds per wall-clock second (default 1, real time; 0: as fast as it runs)")
      ->check(CLI::Range(0, 100));

  std::filesystem::path bench_file;
  BenchOptions bench_options;
  auto* bench_cmd = app.add_subcommand("bench", "run a campaign: its cases × trials, in parallel processes (docs/campaigns.md)");
  bench_cmd->add_option("file", bench_file, "the .act file with the campaign")->type_name("FILE.act");
  bench_cmd->add_option("campaign", bench_options.campaign, "the campaign, when the file has several")->type_name("CAMPAIGN");
  bench_cmd->add_option("-j,--jobs", bench_options.jobs, "trials run at once (default: every core)")->check(CLI::PositiveNumber);
  bench_cmd->add_option("--trials", bench_options.trials, "trials per case (default: the campaign's)")->check(CLI::PositiveNumber);
  bench_cmd->add_option("--retries", bench_options.retries,
                        "recoveries each trial may make, whatever the campaign says (0: without error handling, "
                        "as thesis Appendix B measured)")
      ->check(CLI::Range(0, 100));
  bench_cmd->add_option("--trial-timeout", bench_options.trial_timeout,
                        "wall seconds a trial may take before it is stopped and recorded as a timeout")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  bench_cmd->add_flag("--slurm", bench_options.slurm,
                      "submit the trials as a Slurm job array (sbatch --array), wait for it, and merge the results");
  bench_cmd->add_option("--chunk", bench_options.chunk, "with --slurm: trials per array task (default 10)")
      ->check(CLI::PositiveNumber);
  bench_cmd->add_option("--partition", bench_options.partition, "with --slurm: the partition (default: the cluster's)");
  bench_cmd->add_option("--merge", bench_options.merge,
                        "write a campaign directory's results from its trials (after a Slurm job ended by other means)")
      ->type_name("DIR");

  std::filesystem::path demonstrate_file;
  std::string demonstrate_task;
  DemonstrateOptions demonstrate_options;
  auto* demonstrate_cmd = app.add_subcommand(
      "demonstrate",
      "a simulated human operator performs a task's action in the simulation; writes recording.csv and truth.json "
      "beside the run's outputs, to learn from (thesis 3.1; docs/learning.md)");
  demonstrate_cmd->add_option("file", demonstrate_file, "the .act file whose task to demonstrate")
      ->required()
      ->type_name("FILE.act");
  demonstrate_cmd->add_option("task", demonstrate_task, "the task, when the file has several")->type_name("TASK");
  demonstrate_cmd->add_option("--operator", demonstrate_options.operator_name,
                              "kinesthetic: the operator guides the robot's arm and hand (thesis 3.1.1); vr: a "
                              "free-floating hand, noisier (thesis 3.1.2; on the robot declared with mount = floating, unless --robot)")
      ->capture_default_str()
      ->check(CLI::IsMember({"kinesthetic", "vr"}));

  LearnOptions learn_options;
  auto* learn_cmd = app.add_subcommand(
      "learn", "learn an action from recordings of it: its SEC, roles and primitives (thesis 3.2; docs/learning.md)");
  learn_cmd->add_option("recordings", learn_options.recordings,
                        "recordings of one action: CSV in trace.csv's layout, run directories holding trace.csv, or "
                        "ROS 1 bags (.bag, with --topics)")
      ->required()
      ->type_name("REC");
  learn_cmd->add_option("--name", learn_options.name, "the learned action's id")->required()->type_name("ID");
  learn_cmd->add_option("-o,--output", learn_options.output, "where the .act file goes (default ID.act)")->type_name("FILE");
  learn_cmd->add_option("--truth", learn_options.truth,
                        "the primitives really performed, one per recording: a truth.json (docs/learning.md) or a run's "
                        "trace; prints accuracy and precision (thesis 3.4.1)")
      ->type_name("FILE")
      ->expected(1)
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  learn_cmd->add_option("--out", learn_options.plots,
                        "write per recording segmentation_N.svg (Figures 3.10-3.14, 3.17) and measures_N.svg "
                        "(Figure 3.15) here")
      ->type_name("DIR");
  learn_cmd->add_option("--topics", learn_options.topics,
                        "for .bag recordings (ROS 1, read with python3-rosbag): a JSON file mapping the recording's "
                        "streams to topics, the objects' names and sizes (docs/learning.md)")
      ->type_name("FILE");
  learn_cmd->add_option("--compare", learn_options.compare,
                        "the library action whose primitives to compare the learned ones with, column by column "
                        "(default: the first with the learned SEC)")
      ->type_name("ACTION");
  add_quiet(*learn_cmd);

  auto* adt_cmd = app.add_subcommand("adt", "action data tables: one XML file per executed action (thesis 3.3.1; docs/adt.md)");
  adt_cmd->require_subcommand(1);
  std::vector<std::filesystem::path> adt_files, adt_dirs;
  auto* adt_check_cmd = adt_cmd->add_subcommand("check", "read ADT files strictly; exit 2 naming file, line and element of any error");
  adt_check_cmd->add_option("files", adt_files, "ADT files (adt/NN_ACTION.xml of a run)")->required()->type_name("FILE");
  add_quiet(*adt_check_cmd);
  auto* adt_list_cmd = adt_cmd->add_subcommand("list", "list a database's ADTs: action, objects, outcome, source");
  adt_list_cmd->add_option("dirs", adt_dirs, "folders searched for *.xml, with their subfolders (run directories, a database)")
      ->required()
      ->type_name("DIR");

  CompileOptions compile_options;
  auto* compile_cmd = app.add_subcommand(
      "compile",
      "compile an English instruction (\"Shake the bottle and put it on the tray\") into a task: the action's template "
      "from the ontology, each primitive's parameters from the most similar executed action of a database of action "
      "data tables (thesis 3.3.2; docs/compilation.md). Exit 0 compiled (with --run: and succeeded), 1 it ran and "
      "failed, 2 the instruction, the scene or the database cannot be compiled");
  compile_cmd->add_option("instruction", compile_options.instruction, "the instruction, quoted")
      ->required()
      ->type_name("\"INSTRUCTION\"");
  compile_cmd->add_option("--scene", compile_options.scene,
                          "the scene it is for: a .act file, and the scene's name when the file has several")
      ->required()
      ->type_name("FILE.act[:SCENE]");
  compile_cmd->add_option("--adt-db", compile_options.databases,
                          "a folder of ADTs, searched with its subfolders (run directories, a database; repeatable)")
      ->type_name("DIR")
      ->expected(1)
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  compile_cmd->add_option("-o,--output", compile_options.output, "the compiled .act file (default OUT/compiled.act)")
      ->type_name("FILE");
  compile_cmd->add_flag("--run", compile_options.run,
                        "execute the compiled task; where a column fails, run again with that column's next candidates");
  compile_cmd->add_option("--attempts", compile_options.attempts, "with --run, how many runs at most")
      ->capture_default_str()
      ->check(CLI::Range(1, 100));
  compile_cmd->add_flag("!--no-store", compile_options.store,
                        "with --run, do not copy the executed ADTs into the first --adt-db folder (DIR/compiled/)");
  add_library(*compile_cmd);
  add_quiet(*compile_cmd);
  add_run(*compile_cmd);
  // Its output is tables, not JSON lines; and --out is the compilation's folder.
  compile_cmd->remove_option(compile_cmd->get_option("--json"));
  compile_cmd->get_option("--out")->description(
      "where the compiled task and, with --run, each attempt's run (attempt-N/) go (default lam-out/compile-TIMESTAMP)");

  add_library(*plan_cmd);
  add_quiet(*plan_cmd);
  for (CLI::App* sub : {demonstrate_cmd, learn_cmd, check_cmd, list_cmd, show_cmd, fsm_cmd, plugins_cmd, view_cmd, bench_cmd}) add_library(*sub);
  for (CLI::App* sub : {check_cmd, view_cmd, bench_cmd}) add_quiet(*sub);
  add_robot(*check_cmd, "check every task against this robot, whatever its scene names");
  add_run(*view_cmd);
  add_run(*bench_cmd);
  add_run(*demonstrate_cmd);
  add_quiet(*demonstrate_cmd);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  }

  try {
    if (*check_cmd) return check(check_files, common);
    if (*list_cmd) return list(extra, common);
    if (*show_cmd) return show(action, extra, common, show_json);
    if (*fsm_cmd) return fsm(action, dot, extra, common);
    if (*plugins_cmd) return plugins(common);
    if (*plot_cmd) return plot_pngs(plot_dir);
    if (*adt_check_cmd) return adt_check(adt_files, common.quiet);
    if (*adt_list_cmd) return adt_list(adt_dirs);
    if (*plan_cmd) {
      run_options.seed_given = plan_cmd->count("--seed") > 0;
      return plan(plan_file, plan_goal, plan_options, common, run_options);
    }
    if (*compile_cmd) {
      run_options.seed_given = compile_cmd->count("--seed") > 0;
      return compile(compile_options, common, run_options);
    }
    if (*learn_cmd) {
      learn_options.quiet = common.quiet;
      if (learn_options.output.empty()) learn_options.output = learn_options.name + ".act";
      return learn(learn_options, common);
    }
    if (*demonstrate_cmd) {
      run_options.seed_given = demonstrate_cmd->count("--seed") > 0;
      return demonstrate(demonstrate_file, demonstrate_task, common, run_options, demonstrate_options);
    }
    if (*bench_cmd) {
      if (bench_cmd->count("--seed")) bench_options.seed = run_options.seed;
      if (bench_file.empty() == bench_options.merge.empty()) {
        std::cerr << "lamrun bench: name a campaign file (lamrun bench FILE.act) or a directory to merge (--merge DIR)\n";
        return 2;
      }
      return bench(bench_file, common, run_options, bench_options);
    }
    if (*view_cmd) {
      if (!view_options.live) {
        if (!view_task.empty()) {
          std::cerr << "lamrun view: a TASK is for --live; to view a run, name its directory only\n";
          return 2;
        }
        return view(view_target, view_options);
      }
      run_options.seed_given = view_cmd->count("--seed") > 0;
      return view_live(view_target, view_task, common, run_options, view_options);
    }
    if (run_file.empty()) {
      std::cerr << app.help();
      return 2;
    }
    run_options.seed_given = app.count("--seed") > 0;
    if (!replace_options.scene.empty()) return run_in_scene(run_file, run_task, replace_options, common, run_options);
    return run(run_file, run_task, common, run_options);
  } catch (const std::exception& e) {
    std::cerr << "lamrun: internal error: " << e.what() << "\n";
    return 2;
  }
}
