// The plots a run leaves are valid SVG with the series the docs promise (docs/output.md).

#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <set>

#include "plots.hpp"

namespace lam {
namespace {

/// A 4 s run of one put_on_top-like action: the hand comes down, grasps, lifts.
std::pair<Trace, TaskResult> run() {
  Trace trace;
  for (int k = 0; k <= 400; ++k) {
    TraceSample s;
    s.t = k * 0.01;
    s.action = 1;
    s.column = k < 200 ? 1 : 2;
    s.ee.position = {0.5, 0.0, 0.3 - 0.001 * std::min(k, 200) + 0.001 * std::max(0, k - 200)};
    if (k < 200) s.goal = Eigen::Vector3d(0.5, 0.0, 0.1);
    s.tactile.assign(6, k < 200 ? 0.0 : 2.0);
    s.grasped = k >= 200;
    s.force = {0.0, 0.0, k > 150 && k < 200 ? 5.0 : 0.0};
    s.contact_z = k > 150 && k < 200;
    s.objects["apple"] = {{0.5, 0.0, k < 200 ? 0.04 : 0.04 + 0.001 * (k - 200)}, 0.0};
    s.objects["table"] = {{0.5, 0.0, -0.02}, 0.0};
    s.relations[{"hand", "apple"}] = k < 200 ? Rel::N : Rel::T;
    s.relations[{"apple", "table"}] = k < 250 ? Rel::T : Rel::N;
    trace.add(std::move(s));
  }
  TaskResult result;
  result.task = "lift";
  ActionResult a;
  a.index = 1;
  a.action = "lift";
  a.outcome = "success";
  a.t_start = 0.0;
  a.t_end = 4.0;
  a.bindings = {{"main", "apple"}, {"primary", "table"}};
  a.sec_expected = SecMatrix({{{Role::manipulator, Role::main}, {Rel::N, Rel::T, Rel::T}},
                              {{Role::main, Role::primary}, {Rel::T, Rel::T, Rel::N}}});
  result.actions.push_back(a);
  return {std::move(trace), std::move(result)};
}

std::set<std::string> ids(const std::string& svg) {
  tinyxml2::XMLDocument doc;
  EXPECT_EQ(doc.Parse(svg.c_str()), tinyxml2::XML_SUCCESS) << doc.ErrorStr();
  const tinyxml2::XMLElement* root = doc.RootElement();
  EXPECT_TRUE(root && std::string(root->Name()) == "svg");
  EXPECT_STREQ(root ? root->Attribute("xmlns") : "", "http://www.w3.org/2000/svg");
  std::set<std::string> out;
  std::vector<const tinyxml2::XMLElement*> todo{root};
  while (!todo.empty()) {
    const tinyxml2::XMLElement* e = todo.back();
    todo.pop_back();
    if (!e) continue;
    if (const char* id = e->Attribute("id")) out.insert(id);
    for (const tinyxml2::XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) todo.push_back(c);
  }
  return out;
}

TEST(Plots, TheTimelineIsValidSvgWithEverySeries) {
  const auto [trace, result] = run();
  const std::set<std::string> found = ids(plots::timeline_svg(trace, result));
  for (const char* id : {"ee_x", "ee_y", "ee_z", "goal", "tactile_0", "tactile_5", "force_z", "contact_z", "sec_1_1", "sec_1_2",
                         "action_1"})
    EXPECT_TRUE(found.count(id)) << id;
}

TEST(Plots, TheSecRowsAreColouredByTheMonitoredRelation) {
  const auto [trace, result] = run();
  const std::string svg = plots::timeline_svg(trace, result);
  // The hand row goes N then T: a yellow run and a blue one.
  const auto row = svg.substr(svg.find("id=\"sec_1_1\""), 2000);
  EXPECT_NE(row.find("#f2c12e"), std::string::npos);
  EXPECT_NE(row.find("#1f5fbf"), std::string::npos);
}

TEST(Plots, TheTrajectoryShowsThePathAndTheObjects) {
  const auto [trace, result] = run();
  const std::set<std::string> found = ids(plots::trajectory_svg(trace));
  EXPECT_TRUE(found.count("trajectory"));
  EXPECT_TRUE(found.count("object_apple"));
  EXPECT_FALSE(found.count("object_table"));
}

TEST(Plots, AnEmptyTraceIsAClearError) {
  EXPECT_THROW(plots::trajectory_svg(Trace{}), std::invalid_argument);
}

}  // namespace
}  // namespace lam
