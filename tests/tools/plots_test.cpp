// The plots a run leaves are valid SVG with the series the docs promise (docs/output.md).

#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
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
    s.primitive = k >= 100 && k < 130 ? "(recovery)" : "arm_move";
    s.ee.position = {0.5, 0.0, 0.3 - 0.001 * std::min(k, 200) + 0.001 * std::max(0, k - 200)};
    if (k < 200) s.goal = Eigen::Vector3d(0.5, 0.0, 0.1);
    s.tactile.assign(6, k < 200 ? 0.0 : 2.0);
    s.grasped = k >= 200;
    s.force = {0.0, 0.0, k > 150 && k < 200 ? 5.0 : 0.0};
    s.contact_z = k > 150 && k < 200;
    s.objects["apple"] = {{0.5, 0.0, k < 200 ? 0.04 : 0.04 + 0.001 * (k - 200)}, 0.0, std::nullopt};
    s.objects["table"] = {{0.5, 0.0, -0.02}, 0.0, 0.0};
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
  a.recoveries.push_back({1, "the grasp missed", 1});
  a.sec_expected = SecMatrix({{{Role::manipulator, Role::main}, {Rel::N, Rel::T, Rel::T}},
                              {{Role::main, Role::primary}, {Rel::T, Rel::T, Rel::N}}});
  result.actions.push_back(a);
  result.faults.push_back({0.9, 1, 1, "move(apple, by = (0.01, 0, 0))"});
  // The simulation's table: 1.6 m by 1.2 m, its top at z = 0 under (0.5, 0).
  ViewBody table{"table", ViewBody::Part::table, "", {{ViewShape::Kind::box, {1.6, 1.2, 0.04}, {0, 0, 0}, {}}}};
  trace.describe(7, table);
  trace.describe(8, ViewBody{"apple", ViewBody::Part::object, "#d32f2f", {}});
  TraceSample first = trace.samples().front();
  first.bodies = {{7, {0.5, 0.0, 0.0}, Eigen::Quaterniond::Identity()}};
  Trace with_bodies;
  with_bodies.describe(7, table);
  with_bodies.describe(8, ViewBody{"apple", ViewBody::Part::object, "#d32f2f", {}});
  with_bodies.add(first);
  for (std::size_t k = 1; k < trace.samples().size(); ++k) with_bodies.add(trace.samples()[k]);
  return {std::move(with_bodies), std::move(result)};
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

/// The element with this id, or nullptr.
const tinyxml2::XMLElement* by_id(const tinyxml2::XMLElement* e, const std::string& id) {
  if (!e) return nullptr;
  if (const char* own = e->Attribute("id"); own && id == own) return e;
  for (const tinyxml2::XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement())
    if (const tinyxml2::XMLElement* found = by_id(c, id)) return found;
  return nullptr;
}

/// The texts under an element, in order.
std::vector<std::string> texts(const tinyxml2::XMLElement* e) {
  std::vector<std::string> out;
  if (!e) return out;
  if (std::string(e->Name()) == "text" && e->GetText()) out.push_back(e->GetText());
  for (const tinyxml2::XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement())
    for (std::string t : texts(c)) out.push_back(std::move(t));
  return out;
}

TEST(Plots, EverySeriesHasALegendAboveItsPanel) {
  const auto [trace, result] = run();
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.Parse(plots::timeline_svg(trace, result).c_str()), tinyxml2::XML_SUCCESS);
  const auto position = texts(by_id(doc.RootElement(), "legend_position"));
  EXPECT_EQ(position, (std::vector<std::string>{"x", "y", "z", "target of the running move (x, y, z)"}));
  const auto tactile = texts(by_id(doc.RootElement(), "legend_tactile"));
  ASSERT_EQ(tactile.size(), 6u);
  EXPECT_EQ(tactile[5], "pad 5");
  EXPECT_EQ(texts(by_id(doc.RootElement(), "legend_force")).size(), 2u);
  const auto sec = texts(by_id(doc.RootElement(), "legend_sec"));
  EXPECT_NE(std::find(sec.begin(), sec.end(), "recovery"), sec.end());
  EXPECT_NE(std::find(sec.begin(), sec.end(), "SEC column change"), sec.end());
  // Off the data: each legend's row is above the top of the first panel's frame.
  const tinyxml2::XMLElement* first_line = by_id(doc.RootElement(), "legend_position")->FirstChildElement("line");
  EXPECT_LT(first_line->DoubleAttribute("y1"), 80.0);
}

TEST(Plots, TimeRunsFromZeroWithRoundTicksAndALabel) {
  const auto [trace, result] = run();
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.Parse(plots::timeline_svg(trace, result).c_str()), tinyxml2::XML_SUCCESS);
  const auto ticks = texts(by_id(doc.RootElement(), "time_axis"));
  ASSERT_GE(ticks.size(), 3u);
  EXPECT_EQ(ticks.front(), "0.0");
  EXPECT_EQ(ticks[1], "0.5");
  EXPECT_EQ(ticks.back(), "time (s)");
}

TEST(Plots, ColumnChangesRecoveriesAndFaultsAreMarked) {
  const auto [trace, result] = run();
  const std::string svg = plots::timeline_svg(trace, result);
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.Parse(svg.c_str()), tinyxml2::XML_SUCCESS);
  // One column change (1 to 2 at 2 s), one recovery naming its cause, one fault naming its operation.
  const tinyxml2::XMLElement* columns = by_id(doc.RootElement(), "sec_columns_1");
  ASSERT_NE(columns, nullptr);
  EXPECT_NE(columns->FirstChildElement("line"), nullptr);
  EXPECT_EQ(columns->FirstChildElement("line")->NextSiblingElement("line"), nullptr);
  EXPECT_NE(svg.find("recovery: the grasp missed"), std::string::npos);
  EXPECT_NE(by_id(doc.RootElement(), "recovery_1"), nullptr);
  EXPECT_EQ(texts(by_id(doc.RootElement(), "fault_1")), (std::vector<std::string>{"fault: move(apple, by = (0.01, 0, 0))"}));
  // The SEC rows name the objects as well as the roles.
  EXPECT_EQ(texts(by_id(doc.RootElement(), "sec_1_1")), (std::vector<std::string>{"manipulator, main (hand, apple)"}));
}

TEST(Plots, ActionLabelsNeverOverlap) {
  auto [trace, result] = run();
  // Three short actions in quick succession: their names would run into each other on one line.
  result.actions.clear();
  for (int k = 0; k < 3; ++k) {
    ActionResult a;
    a.index = k + 1;
    a.action = "a_rather_long_action_name";
    a.outcome = "success";
    a.t_start = 0.1 * k;
    a.t_end = 0.1 * k + 0.1;
    result.actions.push_back(a);
  }
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.Parse(plots::timeline_svg(trace, result).c_str()), tinyxml2::XML_SUCCESS);
  std::set<double> rows;
  for (int k = 1; k <= 3; ++k) rows.insert(by_id(doc.RootElement(), "action_" + std::to_string(k))->FirstChildElement("text")->DoubleAttribute("y"));
  EXPECT_EQ(rows.size(), 3u) << "each label on a row of its own";
}

TEST(Plots, TheTrajectoryIsFittedToTheTableTheBaseItsReachAndThePath) {
  const auto [trace, result] = run();
  const std::string svg = plots::trajectory_svg(trace, {Eigen::Vector3d::Zero(), 0.85});
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.Parse(svg.c_str()), tinyxml2::XML_SUCCESS);
  const tinyxml2::XMLElement* root = doc.RootElement();
  const double width = root->DoubleAttribute("width"), height = root->DoubleAttribute("height");
  for (const char* id : {"table", "base", "reach", "trajectory", "trajectory_side", "object_apple"})
    EXPECT_NE(by_id(root, id), nullptr) << id;
  // Every point drawn lies inside the picture.
  std::regex number_pair(R"(([-0-9.]+),([-0-9.]+))");
  for (const char* id : {"trajectory", "trajectory_side"}) {
    const std::string points = by_id(root, id)->Attribute("points");
    for (auto it = std::sregex_iterator(points.begin(), points.end(), number_pair); it != std::sregex_iterator(); ++it) {
      EXPECT_GE(std::stod((*it)[1]), 0.0);
      EXPECT_LE(std::stod((*it)[1]), width);
      EXPECT_GE(std::stod((*it)[2]), 0.0);
      EXPECT_LE(std::stod((*it)[2]), height);
    }
  }
  const tinyxml2::XMLElement* reach = by_id(root, "reach")->FirstChildElement("circle");
  EXPECT_GE(reach->DoubleAttribute("cx") - reach->DoubleAttribute("r"), 0.0);
  EXPECT_LE(reach->DoubleAttribute("cx") + reach->DoubleAttribute("r"), width);
  // The apple in its class's colour; the axes in metres from the base.
  EXPECT_NE(std::string(by_id(root, "object_apple")->FirstChildElement("circle")->Attribute("stroke")), "");
  EXPECT_NE(svg.find("#d32f2f"), std::string::npos);
  EXPECT_NE(svg.find("x from the base (m)"), std::string::npos);
  const auto ticks = texts(by_id(root, "ticks"));
  EXPECT_NE(std::find(ticks.begin(), ticks.end(), "0.0"), ticks.end());
  EXPECT_EQ(std::find(ticks.begin(), ticks.end(), "-0.0"), ticks.end());
}

TEST(Plots, CutPiecesAreDrawnWhereTheyEnded) {
  auto [trace, result] = run();
  Trace with_piece;
  for (const auto& [id, body] : trace.bodies()) with_piece.describe(id, body);
  for (std::size_t k = 0; k < trace.samples().size(); ++k) {
    TraceSample s = trace.samples()[k];
    if (k > 300) s.objects["apple.1"] = {{0.6, 0.1, 0.02}, 0.0, std::nullopt};
    with_piece.add(std::move(s));
  }
  const std::string svg = plots::trajectory_svg(with_piece);
  const auto at = svg.find("id=\"object_apple.1\"");
  ASSERT_NE(at, std::string::npos);
  EXPECT_NE(svg.substr(at, 400).find("fill=\"#d32f2f\""), std::string::npos) << "a piece in the colour of its whole";
}

TEST(Plots, PngsAreRenderedWithLibrsvg) {
  const auto [trace, result] = run();
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "lam_plots_png_test";
  std::filesystem::create_directories(dir);
  plots::write(trace, result, {}, dir);
  ASSERT_EQ(plots::render_png(dir / "timeline.svg", dir / "timeline.png", 1.0), "");
  std::ifstream png(dir / "timeline.png", std::ios::binary);
  unsigned char header[24] = {};
  png.read(reinterpret_cast<char*>(header), 24);
  EXPECT_EQ(std::string(reinterpret_cast<char*>(header) + 1, 3), "PNG");
  const unsigned width = header[16] << 24 | header[17] << 16 | header[18] << 8 | header[19];
  EXPECT_EQ(width, 1400u);
  EXPECT_NE(plots::render_png(dir / "nowhere.svg", dir / "nowhere.png"), "");
  std::filesystem::remove_all(dir);
}

TEST(Plots, AnEmptyTraceIsAClearError) {
  EXPECT_THROW(plots::trajectory_svg(Trace{}), std::invalid_argument);
}

}  // namespace
}  // namespace lam
