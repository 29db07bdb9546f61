#pragma once
// Dynamic movement primitives with joining (thesis 2.1.2.3, eqs. 2.2–2.8, after Kulvicius et al.).
//
//   τ ż = α_z (β_z (r − y) − z) + f              (2.2)   transformation system
//   τ ẏ = z                                      (2.3)
//   r(t) = s + (g − s) min(t/T, 1)               (2.4)   the moving target, linear from s to g
//   f = α_ω (Σ ψ_i w_i v / Σ ψ_i) (g − y_0)      (2.5)
//   v(t) = 1 / (1 + e^{−(α_v/Δt)(τT − t)})       (2.6)   sigmoid canonical system, closed form
//   ψ_i = e^{−(t/(τT) − c_i)² / (2σ²)}           (2.7)
//   α_ω = |g − s| / |g_l − s_l|                  (2.8)
//
// Eq. 2.4 is read as the thesis's text says ("a linear goal function which goes from s to g"),
// and eq. 2.6 is used in its closed form, the solution of the printed differential equation, so
// no integration error accumulates in v. With zero weights every axis follows the same scalar
// profile between start and goal, so a 3-D DMP draws a straight line (Figure 2.6, S1–S4).

#include <vector>

namespace lam::motion {

struct DmpParams {
  double alpha_z = 25.0;  ///< 1/s; with beta_z = alpha_z / 4 the system is critically damped
  double beta_z = 6.25;
  double tau = 1.0;       ///< temporal scaling
  double alpha_v = 0.02;  ///< sigmoid steepness α_v, with the time step Δt below
  double delta_t = 0.001; ///< Δt of eq. 2.6, s
  double width = 0.05;    ///< σ of the Gaussian kernels, in phase units (t / τT)
};

/// α_ω of eq. 2.8: how much learned weights scale for a new start and goal.
double weight_scale(double start, double goal, double learned_start, double learned_goal);

/// A one-dimensional DMP from its state at the start towards `goal`, reaching it after about T.
class Dmp {
 public:
  /// `weights` shape the path (empty: a straight line); `alpha_omega` scales them (eq. 2.8).
  Dmp(double start, double goal, double duration, std::vector<double> weights = {}, double alpha_omega = 1.0,
      DmpParams params = {});

  /// Joining: continue from a position and velocity (those of the movement before), so the
  /// velocity has no jump where one DMP hands over to the next.
  void join(double position, double velocity);

  /// Advances by dt seconds (semi-implicit Euler) and returns the new position.
  double step(double dt);

  double position() const { return y_; }
  double velocity() const { return z_ / p_.tau; }
  double time() const { return t_; }
  double goal() const { return g_; }
  double duration() const { return T_; }
  /// The moving target r(t) and the forcing term f(t) at the current time.
  double target() const;
  double forcing() const;
  /// v(t) of eq. 2.6.
  double phase_gate() const;

 private:
  DmpParams p_;
  double s_, g_, T_;
  std::vector<double> w_, c_;
  double alpha_omega_;
  double y_, z_ = 0.0, y0_, t_ = 0.0;
};

/// Weights of a half-sine bulge (Figure 2.6, S5–S8): w_i = amplitude · sin(π c_i).
std::vector<double> half_sine_weights(std::size_t kernels, double amplitude);

}  // namespace lam::motion
