#include "arm_controller.hpp"

#include <algorithm>
#include <cmath>

#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/chainjnttojacsolver.hpp>

namespace lam::sim {

namespace {

KDL::JntArray to_joints(const std::vector<double>& q) {
  KDL::JntArray out(static_cast<unsigned>(q.size()));
  for (std::size_t i = 0; i < q.size(); ++i) out(static_cast<unsigned>(i)) = q[i];
  return out;
}

motion::Pose to_pose(const KDL::Frame& f) {
  double x, y, z, w;
  f.M.GetQuaternion(x, y, z, w);
  return {Eigen::Vector3d(f.p.x(), f.p.y(), f.p.z()), Eigen::Quaterniond(w, x, y, z).normalized()};
}

KDL::Frame to_frame(const motion::Pose& p) {
  const Eigen::Quaterniond& q = p.orientation;
  return KDL::Frame(KDL::Rotation::Quaternion(q.x(), q.y(), q.z(), q.w()),
                    KDL::Vector(p.position.x(), p.position.y(), p.position.z()));
}

}  // namespace

ArmController::ArmController(const KDL::Chain& chain, ImpedanceGains gains, ArmLimits limits)
    : chain_(chain),
      gains_(gains),
      limits_(std::move(limits)),
      rest_(chain.getNrOfJoints(), 0.0),
      fk_(std::make_unique<KDL::ChainFkSolverPos_recursive>(chain_)),
      jacobian_(std::make_unique<KDL::ChainJntToJacSolver>(chain_)),
      gravity_(std::make_unique<KDL::ChainIdSolver_RNE>(chain_, KDL::Vector(0, 0, -9.81))) {}

ArmController::~ArmController() = default;

motion::Pose ArmController::tcp(const std::vector<double>& q) const {
  KDL::Frame f;
  fk_->JntToCart(to_joints(q), f);
  return to_pose(f);
}

ArmState ArmController::state(const std::vector<double>& q, const std::vector<double>& qdot) const {
  const KDL::JntArray jq = to_joints(q);
  ArmState out;
  KDL::Frame f;
  fk_->JntToCart(jq, f);
  out.tcp = to_pose(f);
  KDL::Jacobian j(chain_.getNrOfJoints());
  jacobian_->JntToJac(jq, j);
  out.jacobian = j.data;
  out.twist = out.jacobian * Eigen::Map<const Eigen::VectorXd>(qdot.data(), static_cast<Eigen::Index>(qdot.size()));
  return out;
}

std::vector<double> ArmController::inverse(const motion::Pose& goal, const std::vector<double>& seed) const {
  KDL::ChainIkSolverPos_LMA ik(chain_, 1e-8, 2000);
  KDL::JntArray out(chain_.getNrOfJoints());
  if (ik.CartToJnt(to_joints(seed), to_frame(goal), out) < 0) return {};
  std::vector<double> q(out.data.data(), out.data.data() + out.rows());
  for (std::size_t i = 0; i < q.size(); ++i) {
    // Out of range, the same turn one revolution on may be in it: a range may reach past ±π.
    if (q[i] < limits_.lower[i] || q[i] > limits_.upper[i])
      q[i] = limits_.lower[i] + std::fmod(std::fmod(q[i] - limits_.lower[i], 2 * M_PI) + 2 * M_PI, 2 * M_PI);
    if (q[i] > limits_.upper[i]) return {};
  }
  const motion::Pose reached = tcp(q);
  if ((reached.position - goal.position).norm() > 1e-3 || reached.orientation.angularDistance(goal.orientation) > 0.5 * M_PI / 180)
    return {};
  return q;
}

std::vector<double> ArmController::torques(const ArmState& state, const std::vector<double>& q,
                                           const std::vector<double>& qdot, const motion::Pose& desired,
                                           const Eigen::Vector3d& force) const {
  const unsigned n = chain_.getNrOfJoints();
  const KDL::JntArray jq = to_joints(q);
  const motion::Pose& now = state.tcp;
  const Eigen::MatrixXd& J = state.jacobian;
  const Eigen::Matrix<double, 6, 1>& twist = state.twist;

  // The spring and damper of eq. 2.9, and the commanded force of eq. 2.13.
  const Eigen::Vector3d dt = gains_.damping_ratio * 2.0 * (gains_.stiffness * gains_.effective_mass).cwiseSqrt();
  const Eigen::Vector3d dr = gains_.damping_ratio * 2.0 * (gains_.rotational_stiffness * gains_.effective_inertia).cwiseSqrt();
  const Eigen::AngleAxisd error(desired.orientation * now.orientation.inverse());
  Eigen::Matrix<double, 6, 1> wrench;
  wrench.head<3>() = gains_.stiffness.cwiseProduct(desired.position - now.position) - dt.cwiseProduct(twist.head<3>()) + force;
  wrench.tail<3>() = gains_.rotational_stiffness.cwiseProduct(error.angle() * error.axis()) - dr.cwiseProduct(twist.tail<3>());
  Eigen::VectorXd tau = J.transpose() * wrench;

  // Gravity: the torques that hold the arm (and the hand lumped on its last link) still.
  KDL::JntArray zero(n), g(n);
  KDL::Wrenches none(chain_.getNrOfSegments(), KDL::Wrench::Zero());
  gravity_->CartToJnt(jq, zero, zero, none, g);
  tau += g.data;

  // The elbow's posture in the null space of the task.
  const Eigen::MatrixXd Jpinv = J.completeOrthogonalDecomposition().pseudoInverse();
  const Eigen::MatrixXd N = Eigen::MatrixXd::Identity(n, n) - J.transpose() * Jpinv.transpose();
  Eigen::VectorXd posture(n);
  for (unsigned i = 0; i < n; ++i) posture(i) = -gains_.null_stiffness * (q[i] - rest_[i]) - gains_.null_damping * qdot[i];
  tau += N * posture;

  std::vector<double> out(n);
  for (unsigned i = 0; i < n; ++i) {
    double t = tau(i) - gains_.joint_damping * qdot[i];
    const double over = std::abs(qdot[i]) - limits_.velocity[i];
    if (over > 0.0) t -= std::copysign(20.0 * over, qdot[i]);  // a brake past the velocity limit
    out[i] = std::clamp(t, -limits_.effort[i], limits_.effort[i]);
  }
  return out;
}

}  // namespace lam::sim
