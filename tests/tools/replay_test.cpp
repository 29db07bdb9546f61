// replay.html's packed trace decodes to what was recorded, within its units (docs/output.md), and
// the page is one self-contained file.

#include <gtest/gtest.h>

#include <cmath>

#include "replay.hpp"

namespace lam {
namespace {

/// A 2 s run: a hand body that moves 10 cm along x, a cube that appears after 1 s (a cut piece).
std::pair<Trace, TaskResult> run() {
  Trace trace;
  trace.describe(0, {"palm", ViewBody::Part::hand, "", {{ViewShape::Kind::box, {0.1, 0.1, 0.04}}}});
  trace.describe(7, {"cube.1", ViewBody::Part::object, "#42a5f5", {{ViewShape::Kind::sphere, {0.02, 0, 0}}}});
  for (int k = 0; k <= 200; ++k) {
    TraceSample s;
    s.t = k * 0.01;
    s.action = 1;
    s.column = k < 100 ? 1 : 2;
    s.primitive = k < 100 ? "arm_move" : "hand_grasp";
    s.ee.position = {0.4 + 0.0005 * k, -0.1, 0.3};
    const Eigen::Quaterniond turn(Eigen::AngleAxisd(0.01 * k, Eigen::Vector3d::UnitZ()));
    s.bodies.push_back({0, s.ee.position, turn});
    // The same rotation written with the other sign every other sample: the packing keeps the nearer one.
    if (k >= 100) s.bodies.push_back({7, {0.5, 0.0, 0.02}, Eigen::Quaterniond(k % 2 ? -1.0 : 1.0, 0, 0, 0)});
    s.relations[{"hand", "cube.1"}] = k < 150 ? Rel::N : Rel::T;
    trace.add(std::move(s));
  }
  TaskResult result;
  result.task = "lift";
  ActionResult a;
  a.index = 1;
  a.action = "lift";
  a.outcome = "success";
  a.columns = 2;
  a.t_end = 2.0;
  a.bindings = {{"main", "cube.1"}};
  a.sec_expected = SecMatrix({{{Role::manipulator, Role::main}, {Rel::N, Rel::T}}});
  result.actions.push_back(a);
  result.faults.push_back({1.5, 1, 2, "move(cube.1, by = (0.01, 0, 0))"});
  return {std::move(trace), std::move(result)};
}

/// The page's decoder, in C++: zigzag varints.
struct Reader {
  const std::vector<std::uint8_t>& bytes;
  std::size_t pos = 0;
  std::int64_t next() {
    std::uint64_t z = 0;
    int shift = 0;
    std::uint8_t b = 0;
    do {
      b = bytes.at(pos++);
      z |= static_cast<std::uint64_t>(b & 0x7f) << shift;
      shift += 7;
    } while (b & 0x80);
    return static_cast<std::int64_t>(z >> 1) ^ -static_cast<std::int64_t>(z & 1);
  }
};

TEST(Replay, PackedSamplesDecodeToTheTraceWithinTheirUnits) {
  const auto [trace, result] = run();
  const nlohmann::json bodies = replay::bodies_json(trace);
  ASSERT_EQ(bodies.size(), 2u);
  EXPECT_EQ(bodies[0]["first"], 0);
  EXPECT_EQ(bodies[1]["first"], 100);
  EXPECT_EQ(bodies[1]["last"], 200);
  const std::vector<std::uint8_t> packed = replay::inflate(replay::deflate(replay::pack_samples(trace)));
  Reader in{packed};
  std::int64_t t = 0, ee[3] = {0, 0, 0}, v[2][7] = {};
  for (std::size_t i = 0; i < trace.samples().size(); ++i) {
    const TraceSample& s = trace.samples()[i];
    t += in.next();
    EXPECT_NEAR(t * 1e-3, s.t, 1e-9);
    for (int k = 0; k < 3; ++k) {
      ee[k] += in.next();
      EXPECT_NEAR(ee[k] * replay::kPositionUnit, s.ee.position[k], replay::kPositionUnit / 2 + 1e-12);
    }
    for (std::size_t b = 0; b < s.bodies.size(); ++b) {
      for (int k = 0; k < 7; ++k) v[b][k] += in.next();
      const ViewPose& p = s.bodies[b];
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(v[b][k] * replay::kPositionUnit, p.position[k], 1e-4);
      const Eigen::Quaterniond q(v[b][3] / replay::kQuaternionUnit, v[b][4] / replay::kQuaternionUnit,
                                 v[b][5] / replay::kQuaternionUnit, v[b][6] / replay::kQuaternionUnit);
      EXPECT_LT(q.angularDistance(p.orientation), 1e-3);
      if (b == 1) {
        EXPECT_GT(q.w(), 0.0) << "the sign flips of the input do not reach the page";
      }
    }
  }
  EXPECT_EQ(in.pos, packed.size());
}

TEST(Replay, Base64IsTheStandardAlphabetWithPadding) {
  EXPECT_EQ(replay::base64({}), "");
  EXPECT_EQ(replay::base64({'f'}), "Zg==");
  EXPECT_EQ(replay::base64({'f', 'o'}), "Zm8=");
  EXPECT_EQ(replay::base64({'f', 'o', 'o', 'b', 'a', 'r'}), "Zm9vYmFy");
  EXPECT_EQ(replay::base64({0xff, 0xef}), "/+8=");
}

TEST(Replay, DataHoldsTracksActionsMarkersAndFaults) {
  const auto [trace, result] = run();
  const nlohmann::json j = replay::replay_json(trace, result, {"lift.act", "toy", "ode", 3});
  EXPECT_EQ(j["samples"], 201);
  EXPECT_EQ(j["tracks"]["column"], nlohmann::json::parse("[[0,1],[100,2]]"));
  EXPECT_EQ(j["tracks"]["primitive"][1], nlohmann::json::parse(R"([100,"hand_grasp"])"));
  const nlohmann::json& row = j["actions"][0]["rows"][0];
  EXPECT_EQ(row["objects"], nlohmann::json::parse(R"(["hand","cube.1"])"));
  EXPECT_EQ(row["observed"], nlohmann::json::parse(R"([[0,"N"],[150,"T"]])"));
  std::vector<std::string> kinds;
  for (const auto& m : j["markers"]) kinds.push_back(m["kind"]);
  EXPECT_EQ(kinds, (std::vector<std::string>{"action", "column", "fault"}));
  EXPECT_EQ(j["faults"][0]["operation"], "move(cube.1, by = (0.01, 0, 0))");
}

TEST(Replay, PageIsSelfContained) {
  auto [trace, result] = run();
  result.task = "lift</script><b>";
  const std::string page = replay::replay_html(trace, result, {"lift.act", "toy", "ode", 3});
  EXPECT_NE(page.find("THREE"), std::string::npos) << "three.js is inlined";
  EXPECT_NE(page.find("OrbitControls"), std::string::npos);
  EXPECT_EQ(page.find("/*@LAM_"), std::string::npos) << "every placeholder is filled";
  EXPECT_EQ(page.find("src=\"http"), std::string::npos) << "nothing is fetched";
  EXPECT_NE(page.find("<title>lam replay: lift&lt;/script&gt;&lt;b&gt;</title>"), std::string::npos);
  // The data cannot close its <script> element early.
  const std::size_t data = page.find("<script id=\"lam-data\"");
  const std::size_t end = page.find("</script>", data);
  EXPECT_NE(page.substr(data, end - data).find(R"(lift<\/script><b>)"), std::string::npos);
}

}  // namespace
}  // namespace lam
