#include "lam/core/motion/dmp.hpp"

#include <cmath>

namespace lam::motion {

double weight_scale(double start, double goal, double learned_start, double learned_goal) {
  const double learned = std::abs(learned_goal - learned_start);
  return learned > 0.0 ? std::abs(goal - start) / learned : 1.0;
}

Dmp::Dmp(double start, double goal, double duration, std::vector<double> weights, double alpha_omega,
         DmpParams params)
    : p_(params), s_(start), g_(goal), T_(duration > 0.0 ? duration : 1e-3), w_(std::move(weights)),
      alpha_omega_(alpha_omega), y_(start), y0_(start) {
  // Kernel centres spread evenly over the phase [0, 1].
  for (std::size_t i = 0; i < w_.size(); ++i)
    c_.push_back(w_.size() == 1 ? 0.5 : static_cast<double>(i) / static_cast<double>(w_.size() - 1));
}

void Dmp::join(double position, double velocity) {
  y_ = position;
  z_ = velocity * p_.tau;
}

double Dmp::target() const { return t_ >= T_ ? g_ : s_ + (g_ - s_) * (t_ / T_); }

double Dmp::phase_gate() const {
  const double x = (p_.alpha_v / p_.delta_t) * (p_.tau * T_ - t_);
  return 1.0 / (1.0 + std::exp(-x));
}

double Dmp::forcing() const {
  if (w_.empty()) return 0.0;
  const double phase = t_ / (p_.tau * T_);
  double num = 0.0, den = 0.0;
  for (std::size_t i = 0; i < w_.size(); ++i) {
    const double d = phase - c_[i];
    const double psi = std::exp(-d * d / (2.0 * p_.width * p_.width));
    num += psi * w_[i];
    den += psi;
  }
  return den > 0.0 ? alpha_omega_ * (num * phase_gate() / den) * (g_ - y0_) : 0.0;
}

double Dmp::step(double dt) {
  const double zdot = (p_.alpha_z * (p_.beta_z * (target() - y_) - z_) + forcing()) / p_.tau;
  z_ += zdot * dt;
  y_ += z_ / p_.tau * dt;
  t_ += dt;
  return y_;
}

std::vector<double> half_sine_weights(std::size_t kernels, double amplitude) {
  std::vector<double> w(kernels);
  for (std::size_t i = 0; i < kernels; ++i) {
    const double c = kernels == 1 ? 0.5 : static_cast<double>(i) / static_cast<double>(kernels - 1);
    w[i] = amplitude * std::sin(M_PI * c);
  }
  return w;
}

}  // namespace lam::motion
