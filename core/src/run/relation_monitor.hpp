#pragma once
// The relations of an action's SEC rows as the robot senses them (thesis 2.1.2.2, Table 2.3):
// from vision alone before the action and after a new picture, and each tick by the action's
// detection rules fusing vision, position, force and touch. Rows that describe one object pair
// (roles declared the same, or bound to one object) are one relation, detected with all their
// rules together.

#include <functional>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "lam/core/action.hpp"
#include "lam/core/perception.hpp"
#include "lam/core/rules.hpp"
#include "lam/core/trace.hpp"

namespace lam::run {

/// The surface distance from a point to an object's bounding box (0 inside it).
double point_distance(const Eigen::Vector3d& p, const PerceivedObject& o);

/// The object of that name in a picture, or nullptr.
const PerceivedObject* find(const std::vector<PerceivedObject>& picture, const std::string& name);

class RelationMonitor {
 public:
  struct Row {
    RolePair pair;
    std::string a, b;  ///< the objects; kHand for the manipulator
  };

  RelationMonitor(const ActionDef& action, const std::map<Role, std::string>& objects, const RuleThresholds& thresholds);

  /// Vision's relations in `picture`: the hand touches an object it holds near the end effector
  /// `ee`; objects touch when their surfaces are within d81. `grasped` is read for hand rows only.
  void from_vision(const std::vector<PerceivedObject>& picture, const Perception& perception, const Eigen::Vector3d& ee,
                   const std::function<bool()>& grasped);
  /// The relations after a tick, from its picture `now`: an object out of the picture is absent
  /// (A); the rest follow the action's detection rules.
  void update(const std::vector<PerceivedObject>& now, const Perception& perception, const Eigen::Vector3d& ee,
              const SensorFlags& flags);

  /// Judge relations between objects by vision (rules 8 and 9) as well as by their own rules.
  void also_by_vision(bool on) { vision_too_ = on; }

  const std::vector<Rel>& relations() const { return relations_; }
  const std::vector<Row>& rows() const { return rows_; }
  const RuleThresholds& thresholds() const { return d_; }

 private:
  Rel hand_relation(const std::string& object) const;

  RuleThresholds d_;
  std::vector<Row> rows_;
  std::vector<std::vector<int>> pair_rules_;  ///< per row: the rules of every row of its object pair
  std::vector<std::vector<int>> pair_rules_with_vision_;  ///< the same and rules 8, 9: while settling
  std::vector<Rel> relations_;
  bool vision_too_ = false;
};

}  // namespace lam::run
