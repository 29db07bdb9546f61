#include "lam/adt/adt_xml.hpp"

#include <cmath>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <tinyxml2.h>

namespace lam::adt {

namespace {

using tinyxml2::XMLElement;
using tinyxml2::XMLPrinter;

// ---- writing

std::string place_text(const ObjectPlace& p) {
  return fmt::format("{:.4f} {:.4f} {:.4f} {:.4f}", p.position.x(), p.position.y(), p.position.z(), p.yaw);
}

// As it is, not normalised: what is read back writes the same text again.
std::string pose_text(const motion::Pose& p) {
  const Eigen::Quaterniond& q = p.orientation;
  return fmt::format("{:.4f} {:.4f} {:.4f} {:.5f} {:.5f} {:.5f} {:.5f}", p.position.x(), p.position.y(),
                     p.position.z(), q.w(), q.x(), q.y(), q.z());
}

std::string seconds(double t) { return fmt::format("{:.3f}", t); }

// Literals: tinyxml2's printer keeps the name of an element open until it closes it.
const char* object_element(Role role) {
  switch (role) {
    case Role::main: return "main_object";
    case Role::primary: return "primary_object";
    case Role::secondary: return "secondary_object";
    case Role::tool: return "tool";
    case Role::load: return "load";
    default: throw std::logic_error("an ADT names no object for this role");
  }
}

const char* act_element(Role role) {
  switch (role) {
    case Role::main: return "main_object_act";
    case Role::primary: return "primary_object_act";
    case Role::secondary: return "secondary_object_act";
    case Role::tool: return "tool_act";
    case Role::load: return "load_act";
    default: throw std::logic_error("an ADT names no object for this role");
  }
}

void text_element(XMLPrinter& out, const char* name, const std::string& text) {
  out.OpenElement(name);
  out.PushText(text.c_str());
  out.CloseElement();
}

// ---- reading

/// The element a reader is at, for messages: "FILE:LINE: <name>: ".
struct Where {
  const std::string& file;
  [[noreturn]] void fail(const XMLElement* e, const std::string& why) const {
    throw AdtError(fmt::format("{}:{}: <{}>: {}", file, e->GetLineNum(), e->Name(), why));
  }
};

/// The children of `e`, each name allowed once unless listed as repeated; unknown names are errors.
std::map<std::string, const XMLElement*> children(const Where& w, const XMLElement* e, const std::set<std::string>& allowed) {
  std::map<std::string, const XMLElement*> out;
  for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
    if (!allowed.count(c->Name())) {
      std::string names;
      for (const std::string& a : allowed) names += (names.empty() ? "" : ", ") + a;
      w.fail(c, fmt::format("unknown element in <{}> (it holds {})", e->Name(), names));
    }
    if (out.count(c->Name())) w.fail(c, fmt::format("appears twice in <{}>", e->Name()));
    out[c->Name()] = c;
  }
  return out;
}

const XMLElement* required(const Where& w, const XMLElement* parent, const std::map<std::string, const XMLElement*>& in,
                           const std::string& name) {
  const auto it = in.find(name);
  if (it == in.end()) w.fail(parent, fmt::format("has no <{}>", name));
  return it->second;
}

std::string text_of(const XMLElement* e) { return e->GetText() ? e->GetText() : ""; }

std::vector<double> numbers(const Where& w, const XMLElement* e, std::size_t count, const char* what) {
  std::istringstream in(text_of(e));
  std::vector<double> out;
  std::string word;
  while (in >> word) {
    try {
      std::size_t used = 0;
      out.push_back(std::stod(word, &used));
      if (used != word.size() || !std::isfinite(out.back())) throw std::invalid_argument(word);
    } catch (const std::logic_error&) {
      w.fail(e, fmt::format("'{}' is not a number; it holds {}", word, what));
    }
  }
  if (out.size() != count) w.fail(e, fmt::format("holds {} numbers, not {}: {}", out.size(), count, what));
  return out;
}

ObjectPlace place_of(const Where& w, const XMLElement* e) {
  const std::vector<double> v = numbers(w, e, 4, "x y z (m) and yaw (rad)");
  return {{v[0], v[1], v[2]}, v[3]};
}

motion::Pose pose_of(const Where& w, const XMLElement* e) {
  const std::vector<double> v = numbers(w, e, 7, "x y z (m) and the quaternion qw qx qy qz");
  motion::Pose p;
  p.position = {v[0], v[1], v[2]};
  const Eigen::Quaterniond q(v[3], v[4], v[5], v[6]);
  if (std::abs(q.norm() - 1.0) > 1e-3) w.fail(e, fmt::format("the quaternion's norm is {:g}, not 1", q.norm()));
  p.orientation = q;  // unit within 1e-3; kept as written
  return p;
}

double time_of(const Where& w, const XMLElement* e) {
  const double t = numbers(w, e, 1, "a time in seconds")[0];
  if (t < 0.0) w.fail(e, "a time cannot be negative");
  return t;
}

std::string nonempty_text(const Where& w, const XMLElement* e) {
  const std::string t = text_of(e);
  if (t.empty()) w.fail(e, "is empty");
  return t;
}

bool is_void(const XMLElement* e) { return !e->FirstChildElement() && text_of(e) == "void"; }

std::optional<AdtObject> object_of(const Where& w, const XMLElement* e) {
  if (is_void(e)) return std::nullopt;
  const auto c = children(w, e, {"name", "class", "pose"});
  AdtObject o;
  o.name = nonempty_text(w, required(w, e, c, "name"));
  o.cls = nonempty_text(w, required(w, e, c, "class"));
  o.pose = place_of(w, required(w, e, c, "pose"));
  return o;
}

ObjectMotion motion_of(const Where& w, const XMLElement* e) {
  ObjectMotion m;
  if (is_void(e)) return m;
  const auto c = children(w, e, {"start", "end"});
  for (const auto& [name, child] : c) {
    std::optional<ObjectPlace> p;
    if (!is_void(child)) p = place_of(w, child);
    (name == "start" ? m.start : m.end) = p;
  }
  if (!c.count("start") || !c.count("end")) w.fail(e, "needs <start> and <end> (or is void)");
  return m;
}

AdtPrimitive primitive_of(const Where& w, const XMLElement* e) {
  AdtPrimitive p;
  const char* name = e->Attribute("name");
  if (!name || !*name) w.fail(e, "needs a name=\"…\" attribute");
  p.name = name;
  const auto c = children(w, e, {"arguments", "start_time", "end_time", "ended", "goal", "offset"});
  p.arguments = c.count("arguments") ? text_of(c.at("arguments")) : "";
  p.start_time = time_of(w, required(w, e, c, "start_time"));
  p.end_time = time_of(w, required(w, e, c, "end_time"));
  if (p.end_time < p.start_time) w.fail(c.at("end_time"), "ends before it starts");
  p.ended = nonempty_text(w, required(w, e, c, "ended"));
  if (p.ended != "done" && p.ended != "failed" && p.ended != "stopped" && p.ended != "interrupted")
    w.fail(c.at("ended"), fmt::format("'{}' is none of done, failed, stopped, interrupted", p.ended));
  if (c.count("goal")) p.goal = pose_of(w, c.at("goal"));
  if (c.count("offset")) {
    const XMLElement* o = c.at("offset");
    const char* role = o->Attribute("role");
    const char* object = o->Attribute("object");
    if (!role || !role_from_name(role)) w.fail(o, "needs role=\"…\", a role name");
    if (!object || !*object) w.fail(o, "needs object=\"…\"");
    p.offset = TargetOffset{role, object, pose_of(w, o)};
  }
  return p;
}

}  // namespace

std::string to_xml(const ActionDataTable& adt) {
  XMLPrinter out;
  out.PushHeader(false, true);
  out.OpenElement("action");
  text_element(out, "instruction", adt.instruction);
  text_element(out, "name", adt.name);
  text_element(out, "refframe", adt.refframe);
  text_element(out, "robot", adt.robot);
  out.OpenElement("outcome");
  out.PushAttribute("sec_match", adt.sec_match ? "true" : "false");
  if (!adt.reason.empty()) out.PushAttribute("reason", adt.reason.c_str());
  out.PushText(adt.outcome.c_str());
  out.CloseElement();
  for (Role role : kObjectRoles) {
    const auto it = adt.objects.find(role);
    out.OpenElement(object_element(role));
    if (it == adt.objects.end()) {
      out.PushText("void");
    } else {
      text_element(out, "name", it->second.name);
      text_element(out, "class", it->second.cls);
      text_element(out, "pose", place_text(it->second.pose));
    }
    out.CloseElement();
  }
  out.OpenElement("recording_data");
  text_element(out, "uri", adt.recording_uri);
  out.CloseElement();
  out.OpenElement("SEC");
  for (const SecLine& line : adt.sec) {
    out.OpenElement("sec_line");
    out.PushAttribute("first", line.first.c_str());
    out.PushAttribute("second", line.second.c_str());
    for (const std::string& v : line.entries) text_element(out, "sec_entry", v);
    out.CloseElement();
  }
  out.CloseElement();
  out.OpenElement("action_chunks");
  for (const ActionChunk& chunk : adt.chunks) {
    out.OpenElement("action_chunk");
    out.PushAttribute("column", chunk.column);
    text_element(out, "context", chunk.context);
    text_element(out, "start_time", seconds(chunk.start_time));
    text_element(out, "end_time", seconds(chunk.end_time));
    out.OpenElement("wrist");
    text_element(out, "start", pose_text(chunk.wrist_start));
    text_element(out, "end", pose_text(chunk.wrist_end));
    out.CloseElement();
    for (Role role : kObjectRoles) {
      out.OpenElement(act_element(role));
      const auto it = chunk.objects.find(role);
      if (it == chunk.objects.end()) {
        out.PushText("void");
      } else {
        text_element(out, "start", it->second.start ? place_text(*it->second.start) : "void");
        text_element(out, "end", it->second.end ? place_text(*it->second.end) : "void");
      }
      out.CloseElement();
    }
    text_element(out, "grasp_ungrasp", chunk.grasp_ungrasp);
    out.OpenElement("primitives");
    for (const AdtPrimitive& p : chunk.primitives) {
      out.OpenElement("primitive");
      out.PushAttribute("name", p.name.c_str());
      text_element(out, "arguments", p.arguments);
      text_element(out, "start_time", seconds(p.start_time));
      text_element(out, "end_time", seconds(p.end_time));
      text_element(out, "ended", p.ended);
      if (p.goal) text_element(out, "goal", pose_text(*p.goal));
      if (p.offset) {
        out.OpenElement("offset");
        out.PushAttribute("role", p.offset->role.c_str());
        out.PushAttribute("object", p.offset->object.c_str());
        out.PushText(pose_text(p.offset->pose).c_str());
        out.CloseElement();
      }
      out.CloseElement();
    }
    out.CloseElement();
    out.CloseElement();
  }
  out.CloseElement();
  out.CloseElement();
  return out.CStr();
}

void write_adt(const std::filesystem::path& path, const ActionDataTable& adt) {
  std::error_code ec;
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), ec);
  std::ofstream out(path);
  out << to_xml(adt);
  if (!out) throw AdtError(fmt::format("{}: cannot be written", path.string()));
}

ActionDataTable parse_adt(const std::string& xml, const std::string& file) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS)
    throw AdtError(fmt::format("{}:{}: not well-formed XML: {}", file, doc.ErrorLineNum(), doc.ErrorStr()));
  const Where w{file};
  const XMLElement* root = doc.RootElement();
  if (!root) throw AdtError(fmt::format("{}: no root element", file));
  if (std::string(root->Name()) != "action") w.fail(root, "the root must be <action>");
  std::set<std::string> top = {"instruction", "name",    "refframe", "robot", "outcome", "recording_data",
                               "SEC",         "action_chunks"};
  for (Role role : kObjectRoles) top.insert(object_element(role));
  const auto c = children(w, root, top);
  ActionDataTable adt;
  adt.instruction = nonempty_text(w, required(w, root, c, "instruction"));
  adt.name = nonempty_text(w, required(w, root, c, "name"));
  adt.refframe = nonempty_text(w, required(w, root, c, "refframe"));
  adt.robot = c.count("robot") ? text_of(c.at("robot")) : "";
  const XMLElement* outcome = required(w, root, c, "outcome");
  adt.outcome = nonempty_text(w, outcome);
  if (adt.outcome != "success" && adt.outcome != "failure")
    w.fail(outcome, fmt::format("'{}' is neither success nor failure", adt.outcome));
  const char* match = outcome->Attribute("sec_match");
  if (!match || (std::string(match) != "true" && std::string(match) != "false"))
    w.fail(outcome, "needs sec_match=\"true\" or \"false\"");
  adt.sec_match = std::string(match) == "true";
  if (const char* reason = outcome->Attribute("reason")) adt.reason = reason;
  for (Role role : kObjectRoles) {
    const auto it = c.find(object_element(role));
    if (it == c.end()) continue;
    if (std::optional<AdtObject> o = object_of(w, it->second)) adt.objects[role] = *o;
  }
  const XMLElement* recording = required(w, root, c, "recording_data");
  adt.recording_uri = nonempty_text(w, required(w, recording, children(w, recording, {"uri"}), "uri"));

  const XMLElement* sec = required(w, root, c, "SEC");
  for (const XMLElement* line = sec->FirstChildElement(); line; line = line->NextSiblingElement()) {
    if (std::string(line->Name()) != "sec_line") w.fail(line, "unknown element in <SEC> (it holds sec_line)");
    SecLine l;
    for (const char* side : {"first", "second"}) {
      const char* v = line->Attribute(side);
      if (!v || !role_from_name(v)) w.fail(line, fmt::format("needs {}=\"…\", a role name", side));
      (std::string(side) == "first" ? l.first : l.second) = v;
    }
    for (const XMLElement* entry = line->FirstChildElement(); entry; entry = entry->NextSiblingElement()) {
      if (std::string(entry->Name()) != "sec_entry") w.fail(entry, "unknown element in <sec_line> (it holds sec_entry)");
      const std::string v = text_of(entry);
      if (v != "N" && v != "T" && v != "A" && v != "*") w.fail(entry, fmt::format("'{}' is none of N, T, A, *", v));
      l.entries.push_back(v);
    }
    if (l.entries.empty()) w.fail(line, "has no sec_entry");
    if (!adt.sec.empty() && l.entries.size() != adt.sec.front().entries.size())
      w.fail(line, fmt::format("has {} entries, the first line {}", l.entries.size(), adt.sec.front().entries.size()));
    adt.sec.push_back(std::move(l));
  }
  if (adt.sec.empty()) w.fail(sec, "has no sec_line");
  const int columns = static_cast<int>(adt.sec.front().entries.size());

  const XMLElement* chunks = required(w, root, c, "action_chunks");
  std::set<std::string> in_chunk = {"context", "start_time", "end_time", "wrist", "grasp_ungrasp", "primitives"};
  for (Role role : kObjectRoles) in_chunk.insert(act_element(role));
  for (const XMLElement* e = chunks->FirstChildElement(); e; e = e->NextSiblingElement()) {
    if (std::string(e->Name()) != "action_chunk") w.fail(e, "unknown element in <action_chunks> (it holds action_chunk)");
    ActionChunk chunk;
    if (e->QueryIntAttribute("column", &chunk.column) != tinyxml2::XML_SUCCESS || chunk.column < 1 || chunk.column >= columns)
      w.fail(e, fmt::format("needs column=\"…\", a column from 1 to {} (the SEC has {})", columns - 1, columns));
    if (!adt.chunks.empty() && chunk.column <= adt.chunks.back().column)
      w.fail(e, fmt::format("column {} comes after column {}", chunk.column, adt.chunks.back().column));
    const auto k = children(w, e, in_chunk);
    chunk.context = text_of(required(w, e, k, "context"));
    chunk.start_time = time_of(w, required(w, e, k, "start_time"));
    chunk.end_time = time_of(w, required(w, e, k, "end_time"));
    if (chunk.end_time < chunk.start_time) w.fail(k.at("end_time"), "ends before it starts");
    const XMLElement* wrist = required(w, e, k, "wrist");
    const auto wk = children(w, wrist, {"start", "end"});
    chunk.wrist_start = pose_of(w, required(w, wrist, wk, "start"));
    chunk.wrist_end = pose_of(w, required(w, wrist, wk, "end"));
    for (Role role : kObjectRoles) {
      const XMLElement* act = required(w, e, k, act_element(role));
      if (!is_void(act)) chunk.objects[role] = motion_of(w, act);
    }
    const XMLElement* grasp = required(w, e, k, "grasp_ungrasp");
    chunk.grasp_ungrasp = text_of(grasp);
    if (chunk.grasp_ungrasp != "grasp" && chunk.grasp_ungrasp != "ungrasp" && chunk.grasp_ungrasp != "none")
      w.fail(grasp, fmt::format("'{}' is none of grasp, ungrasp, none", chunk.grasp_ungrasp));
    const XMLElement* primitives = required(w, e, k, "primitives");
    for (const XMLElement* p = primitives->FirstChildElement(); p; p = p->NextSiblingElement()) {
      if (std::string(p->Name()) != "primitive") w.fail(p, "unknown element in <primitives> (it holds primitive)");
      chunk.primitives.push_back(primitive_of(w, p));
    }
    adt.chunks.push_back(std::move(chunk));
  }
  return adt;
}

ActionDataTable read_adt(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw AdtError(fmt::format("{}: cannot be read", path.string()));
  std::stringstream text;
  text << in.rdbuf();
  return parse_adt(text.str(), path.string());
}

}  // namespace lam::adt
