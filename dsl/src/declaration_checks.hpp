#pragma once
// Checks of what robot and class declarations and arm_move calls say beyond their types: the arm's
// and hand's settings, a preshape's joint vectors, a class's declared frame, and the frame an
// arm_move aims at (docs/dsl.md). Each reports at the offending token and returns false.

#include "ast_adapted.hpp"
#include "error_handler.hpp"
#include "lam/core/object_class.hpp"
#include "lam/core/primitive.hpp"
#include "lam/core/value.hpp"

namespace lam::dsl {

/// frame = NAME(at = (x, y, z)): a length vector, and a name no shape frame has.
bool declared_frame_ok(ErrorHandler& h, const ast::Property& prop, const Call& c);
/// Each argument of a frame parameter (arm_move's `from`): a frame every shape has, or one a class declares.
bool frames_ok(ErrorHandler& h, const ast::Call& c, const PrimitiveCall& bound, const PrimitiveSignature& signature,
               const ClassLibrary& classes);
/// arm = NAME(urdf = "…"); hand = NAME(urdf = "…"[, fingers = N][, tactile = pads | none][, grasp_force = F]).
bool component_ok(ErrorHandler& h, const ast::Property& prop, const Call& c);
/// NAME(q = (joint positions)[, close = (relative joint speeds)][, height = length]).
bool preshape_ok(ErrorHandler& h, const ast::Property& prop, const Call& c);

}  // namespace lam::dsl
