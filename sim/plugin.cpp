// The ODE simulation as a plugin library (liblam_ode.so): `--backend ode`, the default.
#include "ode_backend.hpp"

LAM_PLUGIN(registrar) {
  registrar.add(lam::ComponentKind::backend, "ode",
                "the ODE simulation: the robot from URDF under impedance control, contacts and friction, a 1 ms step",
                [] { return std::make_unique<lam::sim::OdeBackend>(); });
}
