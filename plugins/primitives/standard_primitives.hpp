#pragma once
// The seven primitives of thesis 2.1.2.3 (docs/dsl.md lists their parameters):
// arm_move (DMP with joining to P_goal = T_off · P_obj, eq. 2.1), arm_move_periodic (eqs.
// 2.10–2.12), arm_rotate (axis/angle), arm_exert (parallel force control, eqs. 2.13–2.14),
// hand_preshape, hand_grasp (close by velocity until the pads report contact), hand_release.

#include <memory>
#include <string>

#include "lam/core/plugin.hpp"
#include "lam/core/primitive_runtime.hpp"

namespace lam::primitives {

/// The standard primitive of that name, or nullptr.
std::unique_ptr<Primitive> make(const std::string& name);

/// Registers the seven with their signatures (PrimitiveCatalog::standard()).
void register_all(PluginRegistrar& registrar);

}  // namespace lam::primitives
