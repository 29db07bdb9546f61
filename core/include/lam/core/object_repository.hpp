#pragma once
// A repository of objects, attributes and roles (thesis 4.3, ROAR; docs/replacement.md): for each
// class what the class library says of it (its category, shape, size, mass, grasp and properties),
// and from campaigns which actions it afforded in which role and how often. It ranks the objects
// of a scene as replacements for a missing one.

#include <map>
#include <string>
#include <tuple>
#include <vector>

#include <Eigen/Core>

#include "lam/core/object_class.hpp"

namespace lam {

/// What the class library says of a class, for comparing it with another.
struct ClassFacts {
  std::string cls;
  std::string category;  ///< the root class it descends from: the thesis's categories (Figure 2.15) and lam's
  std::string shape;     ///< box, sphere, cylinder, capsule, vessel
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  ///< the bounding box's sides, longest first, m
  double mass = 0.0;     ///< kg
  std::string grasp;     ///< power, precision, …
  bool cuttable = false; ///< it has a cut_resistance
  bool carries = false;  ///< it has a capacity (a container, a board, a plate)
  bool open = false;     ///< a vessel, open at the top
  /// Longer than twice its next side: a knife, a spoon, a cucumber, a banana.
  bool elongated() const { return size.y() > 0 && size.x() > 2.0 * size.y(); }
};

/// From a campaign's affordances.json (docs/campaigns.md): a class in a role of an action.
struct AffordanceEvidence {
  std::string cls, action, role;
  int successes = 0;
  int trials = 0;
};

/// One use of the missing object: the role it takes in an action of the task.
struct ObjectUse {
  std::string action;
  std::string role;
  bool operator==(const ObjectUse&) const = default;
};

/// How a candidate fares in one use, and on what grounds.
struct UseJudgement {
  ObjectUse use;
  bool acceptable = false;
  double likelihood = 0.0;  ///< that it affords the use, 0–1
  bool from_campaigns = false;
  std::string basis;  ///< "afforded cut as main in 6 of 6 campaign trials", "class similarity 0.81 to cucumber (…)"
};

struct ReplacementCandidate {
  std::string object, cls;
  bool acceptable = false;  ///< in every use
  double likelihood = 0.0;  ///< of affording every use: the product of the uses'
  std::vector<UseJudgement> uses;
};

class ObjectRepository {
 public:
  /// A use is acceptable by the campaigns when the class afforded it in at least this share of
  /// trials, and by its class when the similarity is at least this.
  static constexpr double kAcceptable = 0.5;

  ObjectRepository(const ClassLibrary& classes, std::vector<AffordanceEvidence> evidence);

  ClassFacts facts(const std::string& cls) const;
  /// The campaign evidence for a class in a role of an action, or null.
  const AffordanceEvidence* evidence(const std::string& cls, const ObjectUse& use) const;
  /// How alike two classes are, 0–1, and the features they share, in words.
  std::pair<double, std::string> similarity(const std::string& a, const std::string& b) const;

  /// The present objects (name, class) ranked as replacements for an object of class `missing`
  /// in its uses: acceptable ones first, the most likely first.
  std::vector<ReplacementCandidate> rank(const std::string& missing, const std::vector<ObjectUse>& uses,
                                         const std::vector<std::pair<std::string, std::string>>& present) const;

 private:
  const ClassLibrary& classes_;
  std::map<std::tuple<std::string, std::string, std::string>, AffordanceEvidence> evidence_;
};

}  // namespace lam
