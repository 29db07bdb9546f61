#pragma once
// Everything a set of `.act` files defines, validated and lowered to the core model.

#include <map>
#include <string>
#include <vector>

#include "lam/core/campaign.hpp"
#include "lam/core/object_class.hpp"
#include "lam/core/ontology.hpp"
#include "lam/core/robot.hpp"
#include "lam/core/scene.hpp"
#include "lam/core/task.hpp"

namespace lam::dsl {

struct Program {
  Ontology ontology;
  ClassLibrary classes;
  std::map<std::string, RobotDecl> robots;
  std::map<std::string, Scene> scenes;
  std::vector<Task> tasks;  ///< in the order written
  std::vector<Goal> goals;
  std::vector<Campaign> campaigns;  ///< in the order written
  std::vector<std::string> files;  ///< every file loaded, imports included, in load order

  const Task* find_task(std::string_view name) const;
  const Campaign* find_campaign(std::string_view name) const;
};

}  // namespace lam::dsl
