#pragma once
// The learner's plots (`lamrun learn --out DIR`), SVG for any browser: a recording's segmentation
// — speeds against their thresholds, the motions and their parts, the SEC's columns and the
// primitives found, as thesis Figures 3.10–3.14 and 3.17 show them — and the target measures of
// each arm_move (Figure 3.15).

#include <string>

#include "lam/learning/demonstration.hpp"

namespace lam::learning {

std::string segmentation_svg(const Demonstration& d);
std::string measures_svg(const Demonstration& d);

}  // namespace lam::learning
