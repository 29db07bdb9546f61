#pragma once
// The arm's Cartesian impedance law with gravity compensation (thesis eq. 2.9, with the force
// term of eq. 2.13), computed with KDL on the chain built from the URDF:
//
//   τ = Jᵀ [K_t (p* − p) − D_t ṗ + F_cmd ;  K_r θu(R* Rᵀ) − D_r ω] + g(q) + N (−K_n (q − q_rest) − D_n q̇)
//
// D = 2ζ√(K·m) per axis with an effective mass m; the null-space term (N = I − Jᵀ J⁺ᵀ) keeps the
// redundant elbow near its rest posture. Torques are clipped to the joints' limits, and a joint
// past its velocity limit is braked.

#include <memory>
#include <vector>

#include <Eigen/Dense>
#include <kdl/chain.hpp>

#include "lam/core/motion/cartesian_dmp.hpp"

namespace KDL {
class ChainFkSolverPos_recursive;
class ChainJntToJacSolver;
class ChainIdSolver_RNE;
}  // namespace KDL

namespace lam::sim {

struct ImpedanceGains {
  // The robot declaration's (RobotDecl: stiffness, rotational_stiffness, damping_ratio).
  Eigen::Vector3d stiffness = Eigen::Vector3d::Zero();             ///< N/m
  Eigen::Vector3d rotational_stiffness = Eigen::Vector3d::Zero();  ///< Nm/rad
  double damping_ratio = 0.0;
  double effective_mass = 3.0;     ///< kg, for the translational damping
  double effective_inertia = 0.05;  ///< kg m², for the rotational damping
  double null_stiffness = 5.0;      ///< Nm/rad
  double null_damping = 1.0;        ///< Nm s/rad
  double joint_damping = 0.3;       ///< Nm s/rad on every joint, always
};

struct ArmLimits {
  std::vector<double> effort, velocity, lower, upper;  ///< per joint: Nm, rad/s, rad, rad
};

/// The arm's state at the tool centre point for joint angles q and velocities q̇: pose,
/// Jacobian (6 × n, base frame) and twist J q̇. Computed once a step, for the sensors and the law.
struct ArmState {
  motion::Pose tcp;
  Eigen::MatrixXd jacobian;
  Eigen::Matrix<double, 6, 1> twist = Eigen::Matrix<double, 6, 1>::Zero();
};

class ArmController {
 public:
  ArmController(const KDL::Chain& chain, ImpedanceGains gains, ArmLimits limits);
  ~ArmController();

  /// The tool centre point for joint angles q.
  motion::Pose tcp(const std::vector<double>& q) const;
  ArmState state(const std::vector<double>& q, const std::vector<double>& qdot) const;
  /// Joint angles within the limits that put the tool centre point at `goal`, searched from
  /// `seed`; empty when none is found within 1 mm and 0.5°.
  std::vector<double> inverse(const motion::Pose& goal, const std::vector<double>& seed) const;

  /// The joint torques of the impedance law, in the state `now` (of q, q̇).
  std::vector<double> torques(const ArmState& now, const std::vector<double>& q, const std::vector<double>& qdot,
                              const motion::Pose& desired, const Eigen::Vector3d& force) const;

  void set_rest(std::vector<double> q) { rest_ = std::move(q); }
  std::size_t joints() const { return chain_.getNrOfJoints(); }

 private:
  KDL::Chain chain_;
  ImpedanceGains gains_;
  ArmLimits limits_;
  std::vector<double> rest_;
  std::unique_ptr<KDL::ChainFkSolverPos_recursive> fk_;
  std::unique_ptr<KDL::ChainJntToJacSolver> jacobian_;
  std::unique_ptr<KDL::ChainIdSolver_RNE> gravity_;
};

}  // namespace lam::sim
