#include "lam/adt/adt_from_run.hpp"

#include <fmt/format.h>

#include "lam/core/rel.hpp"

namespace lam::adt {

namespace {

Eigen::Quaterniond heading(double yaw) { return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ())); }

/// The hand's pose at the end of a motion in its target's frame as the motion began.
motion::Pose in_frame_of(const ObjectPlace& target, const motion::Pose& hand) {
  const Eigen::Quaterniond inverse = heading(target.yaw).inverse();
  motion::Pose p;
  p.position = inverse * (hand.position - target.position);
  p.orientation = inverse * hand.orientation;
  return p;
}

std::string sec_entry(Rel r) { return r == Rel::Any ? "*" : std::string(1, to_char(r)); }

/// What changes from column c to c + 1 (0-based), row by row.
std::string context_of(const SecMatrix& sec, std::size_t c) {
  std::string out;
  for (const SecRow& row : sec.rows()) {
    if (c + 1 >= row.values.size() || row.values[c] == row.values[c + 1]) continue;
    out += fmt::format("{}{}: {} → {}", out.empty() ? "" : "; ", to_string(row.pair), sec_entry(row.values[c]),
                       sec_entry(row.values[c + 1]));
  }
  return out.empty() ? "no relation changes" : out;
}

}  // namespace

std::string instruction_of(const ActionResult& action) {
  std::string args;
  for (Role role : kAllRoles) {
    if (role == Role::manipulator || is_support(role)) continue;
    const auto it = action.bindings.find(std::string(role_name(role)));
    if (it == action.bindings.end()) continue;
    args += fmt::format("{}{} = {}", args.empty() ? "" : ", ", role_name(role), it->second);
  }
  return fmt::format("{}({})", action.action, args);
}

ActionDataTable adt_of(const ActionResult& action, const Scene& scene, const std::string& robot,
                       const std::string& recording_uri) {
  ActionDataTable adt;
  adt.instruction = instruction_of(action);
  adt.name = action.action;
  adt.refframe = "world";
  adt.robot = robot;
  adt.outcome = action.outcome == "success" ? "success" : "failure";
  adt.reason = action.reason;
  adt.sec_match = action.sec_match;
  adt.recording_uri = recording_uri;
  const ActionRecord& record = action.record;
  const ColumnEntry* first = record.entries.empty() ? nullptr : &record.entries.front();
  for (Role role : kObjectRoles) {
    const std::string object = action.object(role);
    if (object.empty()) continue;
    AdtObject o;
    o.name = object;
    const SceneObject* declared = scene.find(object);
    o.cls = declared ? declared->cls : object;  // the table has no class but itself
    if (first && first->objects.count(object)) o.pose = first->objects.at(object);
    adt.objects[role] = o;
  }
  for (const SecRow& row : action.sec_expected.rows()) {
    SecLine line{std::string(role_name(row.pair.a)), std::string(role_name(row.pair.b)), {}};
    for (Rel r : row.values) line.entries.push_back(sec_entry(r));
    adt.sec.push_back(std::move(line));
  }

  // The pass that ended the action: the latest entry into each column, a later column's
  // forgotten when an earlier one is entered again (a recovery resumed there).
  std::map<int, const ColumnEntry*> latest;
  for (const ColumnEntry& e : record.entries) {
    latest.erase(latest.upper_bound(e.column), latest.end());
    latest[e.column] = &e;
  }
  const int columns = static_cast<int>(action.sec_expected.columns());
  for (int c = 1; c < columns; ++c) {
    const auto start = latest.find(c);
    if (start == latest.end()) break;
    const auto next = latest.find(c + 1);
    const ColumnEntry* end = next != latest.end() ? next->second : record.end ? &*record.end : nullptr;
    if (!end) break;
    ActionChunk chunk;
    chunk.column = c;
    chunk.context = context_of(action.sec_expected, static_cast<std::size_t>(c - 1));
    chunk.start_time = start->second->t;
    chunk.end_time = end->t;
    chunk.wrist_start = start->second->ee;
    chunk.wrist_end = end->ee;
    for (Role role : kObjectRoles) {
      const std::string object = action.object(role);
      if (object.empty()) continue;
      ObjectMotion m;
      if (auto it = start->second->objects.find(object); it != start->second->objects.end()) m.start = it->second;
      if (auto it = end->objects.find(object); it != end->objects.end()) m.end = it->second;
      chunk.objects[role] = m;
    }
    chunk.grasp_ungrasp = start->second->grasped == end->grasped ? "none" : end->grasped ? "grasp" : "ungrasp";
    for (const ExecutedPrimitive& p : record.primitives) {
      if (p.column != c || p.t_start < chunk.start_time || p.t_start > chunk.end_time) continue;
      AdtPrimitive out;
      out.name = p.call.name;
      for (const Argument& a : p.call.args)
        out.arguments += fmt::format("{}{} = {}", out.arguments.empty() ? "" : ", ", a.name, to_string(a.value));
      out.start_time = p.t_start;
      out.end_time = p.t_end >= 0.0 ? p.t_end : chunk.end_time;
      out.ended = p.ended.empty() ? "interrupted" : p.ended;
      out.goal = p.goal;
      if (p.target_place) {
        out.offset = TargetOffset{p.call.symbol("target"), p.target_object,
                                  in_frame_of(*p.target_place, p.ee_end)};
      }
      chunk.primitives.push_back(std::move(out));
    }
    adt.chunks.push_back(std::move(chunk));
  }
  return adt;
}

}  // namespace lam::adt
