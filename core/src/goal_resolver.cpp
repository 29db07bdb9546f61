#include "lam/core/goal_resolver.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>
#include <fmt/format.h>
#include <fmt/ranges.h>

namespace lam {

double heading_of(const Eigen::Quaterniond& hand, const Eigen::Vector3d& axis) {
  const Eigen::Vector3d a = hand * axis;
  return std::atan2(a.y(), a.x());
}

Eigen::Quaterniond turned(const Eigen::Quaterniond& hand, double angle) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ())) * hand;
}

namespace {

constexpr double kFromAbove = 30.0 * M_PI / 180.0;  ///< an approach within this of straight down takes from above
constexpr double kPalmClearance = 0.005;            ///< m the palm stays over a tall object's top

/// Whether the hand points down (within kFromAbove): its palm is then above its grasp centre.
bool points_down(const motion::Pose& hand) { return (hand.orientation * Eigen::Vector3d::UnitZ()).z() < -std::cos(kFromAbove); }

/// How far a box reaches from its centre along a horizontal direction: its half widths projected
/// on it.
double reach_along(const PerceivedObject& o, const Eigen::Vector3d& dir) {
  return std::abs(dir.x()) * o.extent.x() + std::abs(dir.y()) * o.extent.y();
}

/// The line from what the hand brings to the target, and how far along it the hand goes: until
/// their boxes meet.
struct BringLine {
  Eigen::Vector3d dir;
  double travel = 0.0;
};

std::optional<BringLine> bring_line(const Eigen::Vector3d& from, const PerceivedObject& brought,
                                    const PerceivedObject& target) {
  Eigen::Vector3d line = target.position - from;
  line.z() = 0.0;
  const double apart = line.norm();
  if (apart < 1e-6) return std::nullopt;
  const Eigen::Vector3d dir = line / apart;
  return BringLine{dir, std::max(0.0, apart - reach_along(brought, dir) - reach_along(target, dir))};
}

/// The room kept between a brought object (or the fingers round it) going round another and
/// that object: vision's noise and the sway of a dragged object.
constexpr double kRoundClearance = 0.03;  // m

/// Where the brought object's centre passes when another object stands in its straight way:
/// beside that object, far enough for the brought object and the fingers round it, the shorter
/// way round that keeps out of the arm's inner ring, first level with its near side (before
/// the brought one reaches it), then past its far side; the nearest such object only. Empty when
/// the way is clear. An object counts when its near side is ahead of the brought object's centre,
/// before the meeting, and it is nearer the line than their half widths across it plus the room.
std::vector<Eigen::Vector3d> way_round(const PerceivedObject& brought, const BringLine& line,
                                       const std::vector<PerceivedObject>& others, double hand_out,
                                       const std::optional<double>& palm_low, double palm_out,
                                       const Eigen::Vector3d& base, double inner_reach) {
  const Eigen::Vector3d& x = line.dir;
  const Eigen::Vector3d y(-x.y(), x.x(), 0.0);
  const double brought_along = reach_along(brought, x);
  std::vector<Eigen::Vector3d> via;
  double nearest = std::numeric_limits<double>::infinity();
  for (const PerceivedObject& o : others) {
    // The hand's fingers pass too, and its palm where it passes lower than the other's top.
    const double hand = palm_low && *palm_low < o.top ? std::max(hand_out, palm_out) : hand_out;
    const double brought_across = std::max(reach_along(brought, y), hand);
    Eigen::Vector3d rel = o.position - brought.position;
    rel.z() = 0.0;
    const double along = rel.dot(x), across = rel.dot(y);
    const double o_along = reach_along(o, x), room = brought_across + reach_along(o, y) + kRoundClearance;
    const double near_side = along - o_along;
    const bool ahead = near_side > 0.0 && near_side < line.travel + brought_along;
    if (!ahead || std::abs(across) >= room || along >= nearest) continue;
    nearest = along;
    // Either side: the shorter way to the meeting point beyond it, of those that keep out of the
    // ring round the base where the arm does not reach down to the table; else the one farther out.
    struct Way {
      std::vector<Eigen::Vector3d> points;
      double length = 0.0, out = 0.0;  // out: how near the base it comes
    };
    const Eigen::Vector3d end = brought.position + x * line.travel;
    const auto way = [&](double side) {
      const Eigen::Vector3d beside = y * (across + side * room);
      Way w{{brought.position + x * std::max(0.0, near_side - brought_along) + beside,
             brought.position + x * (along + o_along + brought_along) + beside}};
      w.length = (w.points[0] - brought.position).norm() + (w.points[1] - w.points[0]).norm() + (end - w.points[1]).norm();
      w.out = std::min((w.points[0] - base).head<2>().norm(), (w.points[1] - base).head<2>().norm());
      return w;
    };
    const Way left = way(1.0), right = way(-1.0);
    const bool left_clear = left.out >= inner_reach, right_clear = right.out >= inner_reach;
    const bool take_left = left_clear != right_clear ? left_clear
                           : left_clear              ? left.length < right.length
                                                     : left.out > right.out;
    via = take_left ? left.points : right.points;
  }
  return via;
}

/// bring = OBJ: where the hand goes — OBJ's frame `from`, moved along the line to the target
/// until the two meet, plus the offset in the line's axes — and where it passes first when an
/// object the action names is in the way; nullopt with `error` set when it cannot.
struct BroughtTo {
  Eigen::Vector3d goal;
  std::vector<Eigen::Vector3d> via;
  Eigen::Vector3d frame_now;  ///< the brought object's frame `from` where it is now
};

std::optional<BroughtTo> brought_position(const GoalRequest& r, std::string& error) {
  if (r.target != GoalRequest::Target::object || !r.object) {
    error = fmt::format("arm_move({}, bring = {}): bring needs an object to bring it to", r.target_name, r.bring->name);
    return std::nullopt;
  }
  std::optional<BringLine> line = bring_line(r.bring->position, *r.bring, *r.object);
  if (!line) {
    error = fmt::format("arm_move({}, bring = {}): {} is where {} is", r.target_name, r.bring->name, r.bring->name,
                        r.object->name);
    return std::nullopt;
  }
  const std::optional<Frame> frame = object_frame(*r.bring, r.from, std::nullopt);
  if (!frame) {
    error = fmt::format("arm_move({}, bring = {}): {} has no frame '{}'; its frames are {}", r.target_name, r.bring->name,
                        r.bring->name, r.from, fmt::join(frame_names(*r.bring, std::nullopt), ", "));
    return std::nullopt;
  }
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ() * r.offset.z();
  BroughtTo out;
  out.frame_now = frame->origin;
  Eigen::Vector3d moved = Eigen::Vector3d::Zero();  // how far the brought object has gone at the via point
  // Where the palm passes: the grasp centre's height plus the palm's depth, the hand pointing down.
  std::optional<double> palm_low;
  if (r.palm_depth && points_down(r.hand))
    palm_low = frame->origin.z() + up.z() + *r.palm_depth;
  for (const Eigen::Vector3d& via :
       way_round(*r.bring, *line, r.in_the_way, r.hand_out, palm_low, r.palm_out, r.base, r.inner_reach)) {
    moved = via - r.bring->position;
    moved.z() = 0.0;
    out.via.push_back(frame->origin + moved + up);
  }
  if (!out.via.empty()) {
    line = bring_line(r.bring->position + moved, *r.bring, *r.object);
    if (!line) line = BringLine{Eigen::Vector3d::UnitX(), 0.0};  // the target is where it passed
  }
  const Eigen::Vector3d& x = line->dir;
  const Eigen::Vector3d y(-x.y(), x.x(), 0.0);
  out.goal = frame->origin + moved + x * (line->travel + r.offset.x()) + y * r.offset.y() + up;
  return out;
}

/// A horizontal direction, unit length; nullopt when there is none (straight up or nothing).
std::optional<Eigen::Vector3d> horizontal_direction(Eigen::Vector3d v) {
  v.z() = 0.0;
  if (v.norm() < 1e-9) return std::nullopt;
  return v.normalized();
}

/// An offset given in a horizontal line's axes (x along `dir`, y to its left, z up), in the world's.
Eigen::Vector3d in_line_axes(const Eigen::Vector3d& dir, const Eigen::Vector3d& offset) {
  const Eigen::Vector3d side(-dir.y(), dir.x(), 0.0);
  return dir * offset.x() + side * offset.y() + Eigen::Vector3d::UnitZ() * offset.z();
}

}  // namespace

ResolvedGoal resolve_goal(const GoalRequest& r) {
  ResolvedGoal out;
  using Target = GoalRequest::Target;
  const bool hand_rules = !r.aim_tcp;
  motion::Pose goal = r.hand;
  std::optional<double> yaw;     // an elongated target's major axis (not for one brought to)
  Eigen::Vector3d facing_from;   // where `facing` turns the hand from
  std::optional<Eigen::Vector3d> brought_from;  // bring: the brought object's frame where it is now
  double axes_heading = 0.0;     // the x axis of the call's axes about the vertical: a heading's zero
  if (r.bring) {
    if (r.over) {
      out.error = fmt::format("arm_move({}): bring and over(…) both say where the hand goes: give one", r.target_name);
      return out;
    }
    const std::optional<BroughtTo> at = brought_position(r, out.error);
    if (!at) return out;
    goal.position = facing_from = at->goal;
    out.via = at->via;  // moved below as the goal is, by the hand's own rules
    brought_from = at->frame_now;
  } else {
    // With an object in the hand, the target says where that object goes, wherever in the hand it
    // sits — unless the target is that object itself, not taken back where it was.
    // Aiming the tool centre point itself, it is the hand's point that goes there, held or not.
    const PerceivedObject* held = !r.aim_tcp && r.in_hand && (!r.target_in_hand || r.initial) ? &r.in_hand->now : nullptr;
    Eigen::Vector3d point = r.place;
    double top = r.target == Target::goal ? r.place_top : point.z();
    if (r.target == Target::object) {
      point = r.object->position;
      top = r.object->top;
      // (Not for what the hand holds, taken back to where it was: the grip keeps its turn.)
      if (!(r.in_hand && r.target_in_hand)) yaw = r.object->yaw;
    }
    // Which point of the held object goes to the target (its lowest onto a `top` surface): the
    // hand aims its centre that high above the target point.
    const bool onto = r.from == "top" || r.from == "rest";
    const std::string held_point = r.held_point.value_or(onto ? "bottom" : "center");
    const double held_above = held && held_point == "bottom" ? held->position.z() - bottom_of(*held) : 0.0;
    std::optional<Frame> frame;
    if (r.target == Target::object) {
      frame = object_frame(*r.object, r.from, r.declared);
      if (!frame && r.from == "handle") frame = object_frame(*r.object, "center", r.declared);  // no handle: its centre
      if (!frame) {
        out.error = fmt::format("arm_move({}): {} has no frame '{}'; its frames are {}", r.target_name, r.object->name, r.from,
                                fmt::join(frame_names(*r.object, r.declared), ", "));
        return out;
      }
      // Put onto an open vessel, what fits through its opening comes to rest on its floor.
      if (r.from == "rest" && r.object->floor && held &&
          std::hypot(held->extent.x(), held->extent.y()) <= r.object->opening)
        frame->origin.z() = *r.object->floor;
      point = frame->origin;
      point.z() += held_above;
    } else if (onto) {
      point.z() = top + held_above;
    }
    // Over another object at the target's top: what the hand holds still goes there by the point
    // asked for (its bottom onto a `top`).
    if (r.over) point = {r.over->position.x(), r.over->position.y(), top + held_above};
    if ((r.axes == GoalRequest::Axes::hand || r.axes == GoalRequest::Axes::line) && (r.away_from || r.toward)) {
      out.error = fmt::format("arm_move({}): axes = {} and {} both say which way the offset goes: give one",
                              r.target_name, r.axes == GoalRequest::Axes::hand ? "hand" : r.line ? r.line->text : "line",
                              r.toward ? "toward" : "away_from");
      return out;
    }
    // In the hand's axes, the offset is added once the hand's turns are known (below).
    Eigen::Vector3d offset = r.axes == GoalRequest::Axes::hand ? Eigen::Vector3d::Zero() : r.offset;
    if (frame && r.axes == GoalRequest::Axes::own) offset = frame->direction(offset);
    if (r.axes == GoalRequest::Axes::line) {
      const std::optional<Eigen::Vector3d> dir = r.line ? horizontal_direction(r.line->to - r.line->from) : std::nullopt;
      if (!dir) {
        out.error = fmt::format("arm_move({}): axes = {} has no direction: the two are at the same place",
                                r.target_name, r.line ? r.line->text : "line");
        return out;
      }
      offset = in_line_axes(*dir, offset);
      const Eigen::Vector3d d = r.line->to - r.line->from;
      axes_heading = std::atan2(d.y(), d.x());
    } else if (frame && r.axes == GoalRequest::Axes::own) {
      axes_heading = frame->heading;
    }
    // away_from / toward: the offset's x axis along the line between the two objects.
    for (const auto* other : {&r.away_from, &r.toward}) {
      if (!*other) continue;
      const Eigen::Vector3d away = point - (*other)->position;
      if (const auto dir = horizontal_direction(other == &r.toward ? Eigen::Vector3d(-away) : away))
        offset = in_line_axes(*dir, offset);
    }
    // An offset along the target's major axis: a part of a long object.
    if (!r.along.isZero()) offset += Eigen::AngleAxisd(yaw.value_or(0.0), Eigen::Vector3d::UnitZ()) * r.along;
    // Taking a flat object from above with a preshape that says how high: the grasp centre stays
    // that far above the object's bottom, so that the fingertips clear what it lies on.
    const bool taking = hand_rules && !r.in_hand && r.target == Target::object && !r.initial && r.object_now;
    if (taking && r.grasp_height)
      point.z() = std::max(point.z(), r.object_now->position.z() - (r.object_now->top - r.object_now->position.z()) + *r.grasp_height);
    // Taken from above, a tall object goes in between the fingers only until it meets the palm:
    // the grasp centre stays that far under its top, less a clearance, so that the hand closes
    // round the top instead of coming down on it (a 22 cm bottle in a parallel gripper).
    if (taking && r.palm_depth && r.from == "center" && points_down(r.hand))
      point.z() = std::max(point.z(), r.object_now->top - *r.palm_depth + kPalmClearance);
    // Fingers narrowed to fit into a vessel reach deeper than the preshape's: the grasp centre rises
    // by as much, so that they close where the preshape's would (at an orange's equator, not under it).
    if (hand_rules && !r.in_hand && r.target == Target::object) point.z() += r.fingers_deeper;
    // The object in the hand taken back to where it was goes back as it was, turned as when taken.
    if (r.in_hand && r.initial && r.target_in_hand) goal.orientation = r.in_hand->hand_at_grip;
    goal.position = point + offset;
    if (held && r.target != Target::free) {
      Eigen::Vector3d hand_from_held = r.hand.position - held->position;
      // Turned back as the hand took it, what it holds turns with it: its grip is the hand's own.
      if (r.in_hand && r.initial && r.target_in_hand)
        hand_from_held = goal.orientation * (r.hand.orientation.inverse() * hand_from_held);
      goal.position += hand_from_held;
    }
    facing_from = point;
  }
  if (r.heading) {
    // A known heading, whatever the hand did before: the arm then takes the same posture. From
    // the x axis of the call's axes, or (bearing) from the line from the robot's base to an object.
    const double from_axis =
        r.bearing ? std::atan2(r.bearing->position.y() - r.base.y(), r.bearing->position.x() - r.base.x()) : axes_heading;
    // What is turned: the hand's x axis, or what it holds along its own heading — from its handle
    // to its head, or along the x axis of a long object seen with a yaw (a knife's, towards its tip).
    double held_turn = 0.0;
    if (r.in_hand) {
      const PerceivedObject& o = r.in_hand->now;
      const bool seen_handle = o.handle && (o.position - *o.handle).head<2>().norm() >= 1e-6;
      if (seen_handle || (!o.handle && o.yaw)) held_turn = own_heading(o) - heading_of(r.hand.orientation, Eigen::Vector3d::UnitX());
    }
    const double turn = from_axis + *r.heading - held_turn - heading_of(goal.orientation, Eigen::Vector3d::UnitX());
    goal.orientation = turned(goal.orientation, std::remainder(turn, 2 * M_PI));
  }
  if (yaw && !r.heading) {
    // Turn the hand about the vertical so that its x axis lies along an elongated target (thesis
    // 2.1.2.1): the fingers then close across it; with something in the hand (a knife), across
    // the target, to cut it. A half turn either way will do. A heading given says otherwise.
    const double along = *yaw + (r.in_hand ? M_PI / 2 : 0.0);
    const double turn = along - heading_of(goal.orientation, Eigen::Vector3d::UnitX());
    goal.orientation = turned(goal.orientation, std::remainder(turn, M_PI));
  }
  if (r.facing && (r.facing->position - facing_from).head<2>().norm() > 1e-6) {
    // The open side between the fingers towards a neighbour, so that no finger comes down on it.
    const Eigen::Vector3d to = r.facing->position - facing_from;
    const double turn = std::atan2(to.y(), to.x()) - heading_of(goal.orientation, r.open_side);
    goal.orientation = turned(goal.orientation, std::remainder(turn, 2 * M_PI));
  }
  if (r.yaw && *r.yaw != 0.0) goal.orientation = turned(goal.orientation, *r.yaw);
  if (r.axes == GoalRequest::Axes::hand && !r.bring) goal.position += goal.orientation * r.offset;
  // A hand shaped to strike leads with its fingertip or knuckles: that point, not the empty grasp
  // centre, goes to the goal, the hand turned as it will be there.
  if (hand_rules && r.fingers_lead && !r.in_hand && r.target == Target::object)
    goal.position -= goal.orientation * *r.fingers_lead;
  // A preshape whose fingers meet off the hand's axis puts where they meet on the target.
  if (hand_rules && r.grasp_centre && !r.in_hand && r.target == Target::object)
    goal.position -= goal.orientation * *r.grasp_centre;
  if (brought_from && r.in_hand && r.in_hand->now.name == r.bring->name) {
    // Held, what is brought moves with the hand as gripped, turned as the hand turns: the hand
    // goes where it puts the brought object's frame on the point, wherever in the hand it sits.
    const Eigen::Vector3d grip = r.hand.orientation.inverse() * (*brought_from - r.hand.position);
    goal.position = facing_from - goal.orientation * grip;
  }
  for (Eigen::Vector3d& via : out.via) via += goal.position - facing_from;
  out.pose = goal;
  return out;
}

}  // namespace lam
