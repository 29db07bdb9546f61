// The kinematic backend as a plugin library (liblam_kinematic.so): `--backend kinematic`.
#include "kinematic_backend.hpp"

LAM_PLUGIN(registrar) {
  registrar.add(lam::ComponentKind::backend, "kinematic",
                "mock hardware for fast tests: poses reached at once, grasps by contact, no physics",
                [] { return std::make_unique<lam::kinematic::KinematicBackend>(); });
}
