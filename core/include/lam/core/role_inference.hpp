#pragma once
// Finding the roles of objects from how their touching relations evolve (thesis 3.2.2).

#include <map>
#include <string>
#include <vector>

#include "lam/core/rel.hpp"
#include "lam/core/role.hpp"

namespace lam {

/// The relation of two named objects over the columns (states) of a demonstration.
struct ObjectPairRelations {
  std::string a;
  std::string b;
  std::vector<Rel> values;
};

/// The roles found, each mapped to an object name. Roles that could not be found are absent.
/// Algorithm (thesis 3.2.2): the manipulator/main pair is the one whose relation goes N…T…N and
/// whose manipulator starts and ends touching nothing; main is the object of that pair with its
/// own T→N and N→T changes, unless that object is a tool: held, it touches another object and
/// leaves it again, and main is then that object (thesis Table 2.1: main is defined with regard to
/// the tool); primary makes a T→N change with main, secondary an N→T change;
/// supports are objects constantly touching main, primary or secondary from below (`below`
/// tells, for two objects, whether the first is under the second).
struct InferredRoles {
  std::map<Role, std::string> objects;
  std::vector<std::string> notes;  ///< why each role was chosen, for reports
};

InferredRoles infer_roles(const std::vector<ObjectPairRelations>& relations,
                          const std::map<std::string, double>& heights = {});

}  // namespace lam
