#include "lam/core/motion/cartesian_dmp.hpp"

namespace lam::motion {

namespace {
Dmp axis_dmp(const Pose& s, const Pose& g, int axis, double duration, const std::vector<double>& w,
             double learned, const DmpParams& p) {
  const double a = s.position[axis], b = g.position[axis];
  const double scale = learned > 0.0 ? (g.position - s.position).norm() / learned : 1.0;
  return Dmp(a, b, duration, w, scale, p);
}
}  // namespace

CartesianDmp::CartesianDmp(const Pose& start, const Pose& goal, double duration,
                           const std::array<std::vector<double>, 3>& weights, double learned_distance,
                           DmpParams params)
    : axes_{axis_dmp(start, goal, 0, duration, weights[0], learned_distance, params),
            axis_dmp(start, goal, 1, duration, weights[1], learned_distance, params),
            axis_dmp(start, goal, 2, duration, weights[2], learned_distance, params)},
      angle_(0.0, 0.0, duration, {}, 1.0, params),
      start_orientation_(start.orientation),
      goal_(goal.position) {
  // Euler's rotation theorem: the whole rotation is one angle about one fixed axis.
  const Eigen::AngleAxisd delta(goal.orientation * start.orientation.conjugate());
  if (delta.angle() > 1e-12) axis_ = delta.axis();
  angle_ = Dmp(0.0, delta.angle(), duration, {}, 1.0, params);
}

CartesianDmp::CartesianDmp(const Pose& start, const Eigen::AngleAxisd& turn, double duration, DmpParams params)
    : axes_{Dmp(start.position.x(), start.position.x(), duration, {}, 1.0, params),
            Dmp(start.position.y(), start.position.y(), duration, {}, 1.0, params),
            Dmp(start.position.z(), start.position.z(), duration, {}, 1.0, params)},
      angle_(0.0, turn.angle(), duration, {}, 1.0, params),
      axis_(turn.axis().normalized()),
      start_orientation_(start.orientation),
      goal_(start.position) {}

CartesianDmp::CartesianDmp(const Pose& start, const Eigen::AngleAxisd& turn, const Eigen::Vector3d& pivot,
                           double duration, DmpParams params)
    : CartesianDmp(start, turn, duration, params) {
  pivot_ = pivot;
  start_position_ = start.position;
  goal_ = pivot + Eigen::AngleAxisd(turn.angle(), axis_) * (start.position - pivot);
}

void CartesianDmp::join(const Eigen::Vector3d& position, const Eigen::Vector3d& velocity) {
  for (int i = 0; i < 3; ++i) axes_[i].join(position[i], velocity[i]);
}

Pose CartesianDmp::step(double dt) {
  for (Dmp& d : axes_) d.step(dt);
  angle_.step(dt);
  return pose();
}

Pose CartesianDmp::pose() const {
  Pose p;
  p.position = {axes_[0].position(), axes_[1].position(), axes_[2].position()};
  if (pivot_) p.position = *pivot_ + Eigen::AngleAxisd(angle_.position(), axis_) * (start_position_ - *pivot_);
  p.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(angle_.position(), axis_)) * start_orientation_;
  return p;
}

Eigen::Vector3d CartesianDmp::velocity() const {
  if (pivot_) return (angle_.velocity() * axis_).cross(pose().position - *pivot_);
  return {axes_[0].velocity(), axes_[1].velocity(), axes_[2].velocity()};
}

bool CartesianDmp::reached(double tolerance) const {
  return (pose().position - goal_).norm() <= tolerance && velocity().norm() < 1e-3 &&
         std::abs(angle_.position() - angle_.goal()) < 1e-3;
}

}  // namespace lam::motion
