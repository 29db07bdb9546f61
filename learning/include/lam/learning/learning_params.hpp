#pragma once
// The thresholds by which recordings are segmented and their primitives told apart.

namespace lam::learning {

/// The thresholds of the analysis; the defaults are the thesis's where it gives them (k = 0.8
/// for the arm, 0.3 for the hand, arm_rotate under 5 cm and over 15°) and docs/learning.md says
/// why for the others.
struct LearningParams {
  double relation_debounce = 0.05;  ///< s: a relation that flickers for less is not a change (a poke lasts 0.1 s)
  double filter_window = 0.12;      ///< s: the low-pass moving average
  double arm_speed = 0.01;          ///< m/s: the hand moves when faster (a push goes 2 cm/s) …
  double arm_turn_rate = 0.25;      ///< rad/s: … or turning faster
  double arm_k = 0.8;               ///< eq. 3.2 for the arm
  double small_translation = 0.015; ///< m: a motion shorter and …
  double small_rotation = 0.17;     ///< rad: … turning less is noise, dropped
  double rotate_translation = 0.05; ///< m: arm_rotate moves less …
  double rotate_angle = 0.26;       ///< rad: … and turns more (15°)
  double free_measure = 0.3;        ///< a combined measure (eq. 3.9) above it fits no object: free
  double directionless = 0.05;      ///< m: a motion shorter goes no way to compare with the objects'
  double hand_rate = 0.15;          ///< of a joint's range per second: the hand moves
  double hand_k = 0.3;              ///< eq. 3.2 for the hand
  double small_hand = 0.1;          ///< of the joints' range: a smaller change is noise
  double press_force = 3.0;         ///< N: moving while touching an object, a median upward wrist
                                    ///< force over it is a press (arm_exert)
  double carry_on = 0.02;           ///< m: how far past its end a motion cut short by a change goes
  double cut_window = 0.15;         ///< s: a motion that ends this soon after a change of column
                                    ///< it was still moving at (faster than arm_speed) was cut short
  double slow_start = 0.5;          ///< s: a motion this soon after a change no motion caused
                                    ///< began before it, too slowly to be seen
  double tactile_touch = 0.5;       ///< N summed over the pads: the hand touches something
  double tactile_window = 0.3;      ///< s after a hand motion in which its tactile event may come
  double tactile_lead = 0.2;        ///< s before a hand motion in which its release may begin
};

}  // namespace lam::learning
