#pragma once
// The scene a loaded ODE world holds, written as a MuJoCo model (MJCF), for comparing the two
// engines on the same bodies (docs/performance.md, "ODE beside MuJoCo"): the robot's links,
// joints, masses and collision shapes from its URDF models as lam reads them, the objects and the
// table with the shapes the ODE world built for them, the same 1 ms step and 30 solver sweeps.

#include <string>
#include <vector>

#include "lam/core/robot.hpp"
#include "lam/core/scene.hpp"
#include "ode_backend.hpp"

namespace lam::bench {

struct MjcfScene {
  std::string xml;
  std::vector<std::string> robot_joints;  ///< the robot's moving joints, in tree order
  std::vector<double> robot_q;            ///< where they start: the arm at its `posture`, the hand open
};

/// Throws std::invalid_argument when the robot's models cannot be read.
MjcfScene mjcf_scene(const RobotDecl& robot, const Scene& scene, const ClassLibrary& classes,
                     const sim::OdeBackend& world);

}  // namespace lam::bench
