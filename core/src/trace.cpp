#include "lam/core/trace.hpp"

#include <set>

#include <fmt/format.h>

namespace lam {

std::pair<std::string, std::string> relation_key(const std::string& a, const std::string& b) {
  if (a == kHand) return {a, b};
  if (b == kHand) return {b, a};
  return {std::min(a, b), std::max(a, b)};
}

void Trace::write_csv(std::ostream& out, Columns columns) const {
  const bool engine = columns == Columns::all;
  std::size_t q = 0, pads = 0;
  std::set<std::string> objects;
  std::set<std::pair<std::string, std::string>> pairs;
  for (const TraceSample& s : samples_) {
    q = std::max(q, s.hand_q.size());
    pads = std::max(pads, s.tactile.size());
    for (const auto& [name, o] : s.objects) objects.insert(name);
    for (const auto& [pair, r] : s.relations) pairs.insert(pair);
  }
  std::string header = engine ? "t,action,column,primitive,ee_x,ee_y,ee_z,ee_qw,ee_qx,ee_qy,ee_qz,goal_x,goal_y,goal_z"
                              : "t,ee_x,ee_y,ee_z,ee_qw,ee_qx,ee_qy,ee_qz";
  for (std::size_t i = 0; i < q; ++i) header += fmt::format(",hand_q{}", i);
  for (std::size_t i = 0; i < pads; ++i) header += fmt::format(",tactile_{}", i);
  header += ",grasped,force_x,force_y,force_z,contact_z";
  for (const std::string& o : objects) header += fmt::format(",obj_{0}_x,obj_{0}_y,obj_{0}_z,obj_{0}_yaw", o);
  for (const auto& [a, b] : pairs) header += fmt::format(",rel_{}__{}", a, b);
  if (engine) header += ",primitive_target,primitive_number";
  // After the contract's columns, as more may follow there: what `from = over(…)` is learnt by.
  for (const std::string& o : objects) header += fmt::format(",top_{}", o);
  out << header << "\n";

  auto num = [](double v) { return fmt::format("{:.6g}", v); };
  for (const TraceSample& s : samples_) {
    std::string row = engine ? fmt::format("{:.3f},{},{},{}", s.t, s.action ? std::to_string(s.action) : "",
                                           s.action ? std::to_string(s.column) : "", s.primitive)
                             : fmt::format("{:.3f}", s.t);
    const Eigen::Vector3d& p = s.ee.position;
    const Eigen::Quaterniond& o = s.ee.orientation;
    row += fmt::format(",{},{},{},{},{},{},{}", num(p.x()), num(p.y()), num(p.z()), num(o.w()), num(o.x()), num(o.y()),
                       num(o.z()));
    if (engine) row += s.goal ? fmt::format(",{},{},{}", num(s.goal->x()), num(s.goal->y()), num(s.goal->z())) : ",,,";
    for (std::size_t i = 0; i < q; ++i) row += "," + (i < s.hand_q.size() ? num(s.hand_q[i]) : std::string());
    for (std::size_t i = 0; i < pads; ++i) row += "," + (i < s.tactile.size() ? num(s.tactile[i]) : std::string());
    row += fmt::format(",{},{},{},{},{}", s.grasped ? 1 : 0, num(s.force.x()), num(s.force.y()), num(s.force.z()),
                       s.contact_z ? 1 : 0);
    for (const std::string& name : objects) {
      auto it = s.objects.find(name);
      row += it == s.objects.end() ? ",,,,"
                                   : fmt::format(",{},{},{},{}", num(it->second.position.x()), num(it->second.position.y()),
                                                 num(it->second.position.z()), num(it->second.yaw));
    }
    for (const auto& pair : pairs) {
      auto it = s.relations.find(pair);
      row += ",";
      if (it != s.relations.end()) row += to_char(it->second);
    }
    if (engine) row += fmt::format(",{},{}", s.primitive_target, s.primitive_number ? std::to_string(s.primitive_number) : "");
    for (const std::string& name : objects) {
      auto it = s.objects.find(name);
      row += ",";
      if (it != s.objects.end() && it->second.top) row += num(*it->second.top);
    }
    out << row << "\n";
  }
}

}  // namespace lam
