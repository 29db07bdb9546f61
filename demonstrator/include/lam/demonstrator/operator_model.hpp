#pragma once
// How a simulated human operator moves (docs/learning.md, "lamrun demonstrate"): the numbers
// that make a demonstration a person's and not a controller's. Two operators, after thesis 3.1:
// kinesthetic guidance (the operator holds the robot's arm: slow, smooth, the arm's mass damps
// the tremor) and virtual reality (a free-floating hand on a game controller: faster, noisier,
// with more wasted motion).

#include <optional>
#include <string>
#include <string_view>

namespace lam::demonstrator {

struct OperatorModel {
  std::string name;
  /// Reaches: a minimum-jerk submovement lasts `reach_time_base` + distance / `reach_speed`.
  double reach_speed = 0.2;      ///< m/s
  double reach_time_base = 0.5;  ///< s
  /// Rotations last `reach_time_base` + angle / `turn_speed`.
  double turn_speed = 1.0;  ///< rad/s
  /// A via point off the straight line, on a share of reaches, up to this far aside (of the
  /// distance, and at most `via_max`).
  double via_probability = 0.5;
  double via_aside = 0.15;
  double via_max = 0.05;  ///< m
  /// Where the reach first ends: off the goal along the way by up to this share of the distance
  /// (over or short, at most `miss_max`), then corrected by a small second submovement.
  double miss = 0.08;
  double miss_max = 0.02;  ///< m
  /// A pause before a primitive (reaction, looking): up to this long; and now and then a longer
  /// hesitation in the middle of a reach.
  double reaction_max = 0.3;  ///< s
  double hesitation_probability = 0.15;
  double hesitation_max = 0.5;  ///< s
  /// Physiological tremor: a few sinusoids in 8–12 Hz, this amplitude in all.
  double tremor = 0.0015;  ///< m
  /// Small unnecessary motions while the hand works or waits: how often (per primitive) and how
  /// far the arm wanders and comes back.
  double wander_probability = 0.1;
  double wander = 0.006;  ///< m
  /// The hand put in another preshape before the intended one, now and then.
  double preshape_change_probability = 0.1;
  /// The fingers closed and opened at this share of the primitive's speed, or up to 1.
  double finger_speed_min = 0.6;

  static OperatorModel kinesthetic();
  static OperatorModel vr();
};

/// The model of that name (kinesthetic, vr), or nothing.
std::optional<OperatorModel> operator_model(std::string_view name);

}  // namespace lam::demonstrator
