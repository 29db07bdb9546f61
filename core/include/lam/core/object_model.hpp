#pragma once
// One object of a scene as the backends and the primitives use it: its class's properties (with
// inheritance) and the scene's overrides resolved once into typed fields, with the defaults in
// one place and a property that cannot be simulated refused by name (docs/dsl.md, classes).

#include <optional>
#include <string>

#include <Eigen/Core>

#include "lam/core/frames.hpp"
#include "lam/core/object_class.hpp"
#include "lam/core/object_shape.hpp"
#include "lam/core/scene.hpp"

namespace lam {

/// A lid's thread (thread_pitch, thread_turns): how far one turn screws it on, the turns from tight to free.
struct ThreadSpec {
  double pitch = 0.0;
  double turns = 0.0;
};

struct ObjectModel {
  static constexpr double kDefaultMass = 0.1;      ///< kg, where a class gives none
  static constexpr double kDefaultFriction = 0.5;  ///< where a class gives none
  static constexpr int kMaxParticles = 500;

  std::string name;
  std::string cls;
  ObjectShape shape;
  double mass = kDefaultMass;                      ///< kg; a liquid's is shared by its particles
  double friction = kDefaultFriction;
  std::optional<std::string> grasp;                ///< the grasp type it is taken with
  std::optional<std::string> color;
  std::optional<double> cut_resistance;            ///< N/m; absent: not cuttable
  std::optional<double> capacity;                  ///< kg a container or board carries
  std::optional<double> break_force;               ///< N; a part joined to what it touches
  std::optional<double> break_torque;              ///< N m
  std::optional<ThreadSpec> thread;                ///< a lid
  std::optional<DeclaredFrame> frame;              ///< a frame the class declares (`frame = grip(at = …)`)
  int particles = 1;                               ///< a liquid or grain: this many bodies
  bool blade = false;                              ///< a knife: it cuts what it is pressed and drawn across
  bool draws = false;                              ///< a pipette: held, it draws in the liquid its tip is in
  bool flows = false;                              ///< a liquid (a drop, a one-body sample): a pipette draws it

  bool liquid() const { return particles > 1; }
};

/// Resolves `object`'s properties; throws std::invalid_argument, the message starting "object
/// NAME: ", when its class has no shape or a property cannot be simulated (a particle count that is
/// not a whole number from 1 to 500, particles that are not spheres, a thread half declared or not
/// above 0, a liquid that is a part or a lid).
ObjectModel object_model(const SceneObject& object, const ClassLibrary& classes);

/// The shape of a class (with inheritance); nullopt when neither it nor a parent sets one (a
/// category such as round_fruit). Throws std::invalid_argument for a shape that cannot be read.
std::optional<ObjectShape> class_shape(std::string_view cls, const ClassLibrary& classes);

}  // namespace lam
