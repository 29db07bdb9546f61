// The learner's plots: what they draw is what the analysis found.

#include "lam/learning/plots.hpp"

#include <gtest/gtest.h>

#include "synthetic_recording.hpp"

namespace lam::learning {
namespace {

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

Demonstration reach_and_grasp() {
  testing::SyntheticRecording s({0.4, 0.2, 0.3}, 2);
  s.object("apple", {0.6, -0.1, 0.05});
  s.object("table", {0.5, 0.0, -0.01});
  s.relation("apple", "table", Rel::T);
  s.relation("hand", "apple", Rel::N);
  s.relation("hand", "table", Rel::N);
  testing::Phase above;
  above.to = {0.6, -0.1, 0.15};
  above.duration = 1.5;
  testing::Phase down;
  down.to = {0.6, -0.1, 0.06};
  testing::Phase grasp;
  grasp.to = down.to;
  grasp.q = Eigen::VectorXd::Constant(2, 0.8);
  grasp.tactile = 3;
  grasp.grasped = true;
  grasp.relations = {{"hand|apple", Rel::T}};
  testing::Phase release = grasp;
  release.q = Eigen::VectorXd::Zero(2);
  release.tactile = 0;
  release.grasped = false;
  release.relations = {{"hand|apple", Rel::N}};
  testing::Phase up;
  up.to = {0.6, -0.1, 0.2};
  s.wait(0.3).then(above).then(down).then(grasp).wait(0.3).then(release).then(up).wait(0.3);
  return analyse(s.build());
}

TEST(Plots, TheSegmentationShowsEveryPartColumnAndPrimitiveFound) {
  const Demonstration d = reach_and_grasp();
  ASSERT_FALSE(d.primitives.empty());
  const std::string svg = segmentation_svg(d);
  EXPECT_EQ(count(svg, "class='primitive'"), d.primitives.size());
  EXPECT_EQ(count(svg, "class='column'"), d.column_start.size());
  EXPECT_EQ(count(svg, "class='part'"), d.arm_segmentation.parts.size() + d.hand_segmentation.parts.size());
  EXPECT_EQ(svg.rfind("</svg>\n"), svg.size() - 7);
}

TEST(Plots, TheMeasuresHaveABarPerObjectPerMove) {
  const Demonstration d = reach_and_grasp();
  std::size_t bars = 0;
  for (const LearnedPrimitive& p : d.primitives) bars += 3 * p.candidates.size();
  EXPECT_GT(bars, 0u);
  EXPECT_EQ(count(measures_svg(d), "class='measure'"), bars);
}

}  // namespace
}  // namespace lam::learning
