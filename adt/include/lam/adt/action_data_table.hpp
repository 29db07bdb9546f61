#pragma once
// An action data table (ADT, thesis 3.3.1, Figure 3.20): one executed action with its objects,
// its SEC and, per action chunk (the time between two SEC columns), the objects' poses at the
// chunk's start and end and the primitives with the parameters they ran with. docs/adt.md.

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "lam/core/action_record.hpp"
#include "lam/core/role.hpp"

namespace lam::adt {

/// The roles an ADT names objects for (Figure 3.20's main_object … and the ACAT tools' tool and
/// load), in the order they are written.
inline constexpr std::array kObjectRoles = {Role::main, Role::primary, Role::secondary, Role::tool, Role::load};

struct AdtObject {
  std::string name;
  std::string cls;    ///< its class in the scene
  ObjectPlace pose;   ///< where it was as the action began
};

/// Where an object was at a chunk's start and end; absent ("void") where it was not seen.
struct ObjectMotion {
  std::optional<ObjectPlace> start, end;
};

/// T_off of a motion (thesis 2.1.2.3): where the hand ended, in the frame of its target as the
/// motion began (origin at the target's centre, x along its heading, z up).
struct TargetOffset {
  std::string role;      ///< the target role, e.g. main
  std::string object;    ///< the object it named
  motion::Pose pose;     ///< the tool centre point in that frame
};

struct AdtPrimitive {
  std::string name;       ///< arm_move, hand_grasp, …
  std::string arguments;  ///< as the action writes them: "main, from = top, offset = (0, 0, 10 cm)"
  double start_time = 0.0, end_time = 0.0;
  std::string ended;      ///< done, failed, stopped, interrupted (lam/core/action_record.hpp)
  std::optional<motion::Pose> goal;    ///< where it sent the hand, world frame
  std::optional<TargetOffset> offset;  ///< where the hand ended relative to its target
};

/// The part of the action between SEC columns `column` and `column` + 1.
struct ActionChunk {
  int column = 0;                 ///< 1-based
  std::string context;            ///< a sentence: what changes, e.g. "manipulator, main: N → T"
  double start_time = 0.0, end_time = 0.0;
  motion::Pose wrist_start, wrist_end;
  std::map<Role, ObjectMotion> objects;  ///< for kObjectRoles; a role without an object is void
  std::string grasp_ungrasp;      ///< grasp, ungrasp or none: what the grasp sensor did
  std::vector<AdtPrimitive> primitives;
};

struct SecLine {
  std::string first, second;  ///< role names
  std::vector<std::string> entries;  ///< N, T, A or * (either)
};

struct ActionDataTable {
  std::string instruction;  ///< the invocation, e.g. "put_on_top(main = cube1, …, secondary = box1)"
  std::string name;         ///< the action's id
  std::string refframe;     ///< the frame poses are in
  std::string robot;
  std::string outcome;      ///< success or failure
  std::string reason;       ///< why it failed; empty on success
  bool sec_match = false;   ///< whether the observed SEC was the action's
  std::map<Role, AdtObject> objects;
  std::string recording_uri;  ///< the run's trace.csv, relative to the ADT
  std::vector<SecLine> sec;
  std::vector<ActionChunk> chunks;
};

}  // namespace lam::adt
