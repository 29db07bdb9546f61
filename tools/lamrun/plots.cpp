#include "plots.hpp"
#include "xml_escape.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <stdexcept>

#include <cairo.h>
#include <fmt/format.h>
#include <librsvg/rsvg.h>

namespace lam::plots {

namespace {

using tools::xml_escape;

constexpr double kWidth = 1400, kLeft = 300, kRight = 20;
constexpr std::size_t kMaxPoints = 2000;  // per series: enough for the eye, small files

std::size_t stride(std::size_t n) { return std::max<std::size_t>(1, n / kMaxPoints); }

/// A round tick step for `span` with at most `ticks` ticks.
double nice_step(double span, int ticks) {
  for (double step : {0.05, 0.1, 0.2, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 30.0, 60.0, 120.0, 300.0, 600.0})
    if (span / step <= ticks) return step;
  return 1200.0;
}

/// A tick value as written: as many decimals as the step needs, and never "-0".
std::string tick_label(double v, double step) {
  const int decimals = step >= 1 ? 0 : step >= 0.1 ? 1 : 2;
  const double rounded = std::round(v / step) * step;
  return fmt::format("{:.{}f}", std::abs(rounded) < step / 2 ? 0.0 : rounded, decimals);
}

/// The width of a text in pixels at `font` size, sans-serif (an estimate good enough to keep
/// labels apart).
double text_width(const std::string& text, double font) { return 0.58 * font * static_cast<double>(text.size()); }

/// Places labels where they overlap no label or marker placed before them.
class LabelPlacer {
 public:
  /// A region labels must keep off (a marker).
  void block(double x0, double y0, double x1, double y1) { taken_.push_back({x0, y0, x1, y1}); }
  /// Where the baseline of `text` goes near the point (x, y): right of it, left, above, below,
  /// then further out, the first free place.
  std::pair<double, double> place(double x, double y, const std::string& text, double font) {
    const double w = text_width(text, font), h = font;
    std::pair<double, double> best{x + 7, y - 4};
    for (int ring = 0; ring < 6; ++ring) {
      const double d = ring * (h + 2);
      for (const auto& [cx, cy] : {std::pair{x + 7, y - 4 - d}, std::pair{x + 7, y + h + 2 + d},
                                   std::pair{x - 7 - w, y - 4 - d}, std::pair{x - 7 - w, y + h + 2 + d}}) {
        if (!free(cx, cy - h, cx + w, cy + 2)) continue;
        block(cx, cy - h, cx + w, cy + 2);
        return {cx, cy};
      }
    }
    block(best.first, best.second - h, best.first + w, best.second + 2);
    return best;
  }

 private:
  struct Box {
    double x0, y0, x1, y1;
  };
  bool free(double x0, double y0, double x1, double y1) const {
    return std::none_of(taken_.begin(), taken_.end(),
                        [&](const Box& b) { return x0 < b.x1 && b.x0 < x1 && y0 < b.y1 && b.y0 < y1; });
  }
  std::vector<Box> taken_;
};

// ---------------------------------------------------------------- timeline

/// Maps time to x across the plot's width, from 0 s.
struct TimeAxis {
  double t1 = 1;
  double x(double t) const { return kLeft + t / t1 * (kWidth - kLeft - kRight); }
};

/// A panel: a band of the figure with its own value range.
struct Panel {
  double top, height, lo, hi;
  double y(double v) const { return top + height - (v - lo) / (hi - lo) * height; }
};

void frame(std::string& svg, const Panel& p, const std::string& title, const std::string& unit) {
  svg += fmt::format(R"(<rect x="{}" y="{}" width="{}" height="{}" fill="none" stroke="#999"/>)"
                     "\n",
                     kLeft, p.top, kWidth - kLeft - kRight, p.height);
  svg += fmt::format(R"(<text x="8" y="{:.1f}" font-size="12" font-weight="bold">{}</text>)"
                     "\n",
                     p.top + 14, xml_escape(title));
  for (int k = 0; k <= 2; ++k) {
    const double v = p.lo + (p.hi - p.lo) * k / 2.0;
    svg += fmt::format(R"(<text x="{}" y="{:.1f}" font-size="10" text-anchor="end">{:.3g} {}</text>)"
                       "\n",
                       kLeft - 4, p.y(v) + 3, v, unit);
  }
}

template <typename Value>
void line(std::string& svg, const std::vector<TraceSample>& s, const TimeAxis& ax, const Panel& p, const std::string& id,
          const std::string& colour, Value value) {
  std::string points;
  for (std::size_t i = 0; i < s.size(); i += stride(s.size()))
    points += fmt::format("{:.1f},{:.1f} ", ax.x(s[i].t), p.y(std::clamp(value(s[i]), p.lo, p.hi)));
  svg += fmt::format(R"(<polyline id="{}" fill="none" stroke="{}" stroke-width="1.2" points="{}"/>)"
                     "\n",
                     id, colour, points);
}

/// One legend entry: how it is drawn, and its label.
struct Key {
  enum class Mark { line, circle, band, tick } mark;
  std::string colour, label;
};

/// A panel's legend, in a row just above it (off the data), left to right.
void legend(std::string& svg, const std::string& id, double y, const std::vector<Key>& keys) {
  std::string out;
  double x = kLeft;
  for (const Key& k : keys) {
    switch (k.mark) {
      case Key::Mark::line:
        out += fmt::format(R"(<line x1="{:.1f}" y1="{:.1f}" x2="{:.1f}" y2="{:.1f}" stroke="{}" stroke-width="2"/>)", x,
                           y - 4, x + 16, y - 4, k.colour);
        break;
      case Key::Mark::circle:
        out += fmt::format(R"(<circle cx="{:.1f}" cy="{:.1f}" r="3" fill="none" stroke="{}"/>)", x + 8, y - 4, k.colour);
        break;
      case Key::Mark::band:
        out += fmt::format(R"(<rect x="{:.1f}" y="{:.1f}" width="16" height="9" fill="{}"/>)", x, y - 9, k.colour);
        break;
      case Key::Mark::tick:
        out += fmt::format(R"(<line x1="{:.1f}" y1="{:.1f}" x2="{:.1f}" y2="{:.1f}" stroke="{}" stroke-width="2"/>)", x + 8,
                           y - 10, x + 8, y + 1, k.colour);
        break;
    }
    out += fmt::format(R"(<text x="{:.1f}" y="{:.1f}" font-size="10">{}</text>)", x + 20, y, xml_escape(k.label));
    x += 20 + text_width(k.label, 10) + 16;
  }
  svg += fmt::format("<g id=\"legend_{}\">{}</g>\n", id, out);
}

std::string colour_of(Rel r) {
  switch (r) {
    case Rel::T: return "#1f5fbf";  // blue: touching
    case Rel::N: return "#f2c12e";  // yellow: not touching
    default: return "#b0b0b0";      // grey: absent or don't care
  }
}

constexpr const char* kRecoveryColour = "#ff9800";
constexpr const char* kFaultColour = "#c62828";

/// Where labels along the top go: in the first of a few rows where they overlap nothing.
class TopLabels {
 public:
  static constexpr int kRows = 3;
  double place(double x, const std::string& text) {
    const double w = text_width(text, 11);
    for (int row = 0; row < kRows; ++row) {
      if (ends_[row] <= x) {
        ends_[row] = x + w + 8;
        return 16.0 + 14.0 * row;
      }
    }
    const int row = static_cast<int>(std::min_element(ends_, ends_ + kRows) - ends_);
    ends_[row] = x + w + 8;
    return 16.0 + 14.0 * row;
  }

 private:
  double ends_[kRows] = {0, 0, 0};
};

}  // namespace

std::string timeline_svg(const Trace& trace, const TaskResult& result) {
  const std::vector<TraceSample>& s = trace.samples();
  if (s.empty()) throw std::invalid_argument("the trace is empty: nothing to plot");
  const TimeAxis ax{std::max(s.back().t, 1e-3)};

  // Ranges from the data.
  double pmin = 1e9, pmax = -1e9, tmax = 1.0, fmin = 0.0, fmax = 1.0;
  for (const TraceSample& x : s) {
    pmin = std::min({pmin, x.ee.position.x(), x.ee.position.y(), x.ee.position.z()});
    pmax = std::max({pmax, x.ee.position.x(), x.ee.position.y(), x.ee.position.z()});
    for (double v : x.tactile) tmax = std::max(tmax, v);
    fmin = std::min(fmin, x.force.z());
    fmax = std::max(fmax, x.force.z());
  }
  std::size_t sec_rows = 0;
  for (const ActionResult& a : result.actions) sec_rows += a.outcome == "not_run" ? 0 : a.sec_expected.rows().size();

  constexpr double kLegendGap = 44;  // between panels: the next panel's legend row
  const double labels_bottom = 16.0 + 14.0 * TopLabels::kRows;
  const Panel position{labels_bottom + kLegendGap - 14, 170, pmin - 0.02, pmax + 0.02};
  const Panel tactile{position.top + position.height + kLegendGap, 110, 0.0, tmax * 1.1};
  const Panel force{tactile.top + tactile.height + kLegendGap, 110, fmin - 1.0, fmax * 1.1 + 1.0};
  const double sec_top = force.top + force.height + kLegendGap, row_h = 16;
  const double sec_bottom = sec_top + row_h * static_cast<double>(std::max<std::size_t>(sec_rows, 1));
  const double height = sec_bottom + 50;

  std::string svg = fmt::format(
      R"(<?xml version="1.0" encoding="UTF-8"?>)"
      "\n"
      R"(<svg xmlns="http://www.w3.org/2000/svg" width="{}" height="{:.0f}" viewBox="0 0 {} {:.0f}" font-family="sans-serif">)"
      "\n"
      R"(<title>{}: end effector, tactile, force and SEC over time</title>)"
      "\n"
      R"(<rect width="100%" height="100%" fill="white"/>)"
      "\n",
      kWidth, height, kWidth, height, xml_escape(result.task));

  // The time grid, behind everything, from 0 s in round steps.
  const double step = nice_step(ax.t1, 14);
  std::string grid, ticks;
  for (double k = 0; k * step <= ax.t1 + 1e-9; ++k) {
    const double t = k * step;
    grid += fmt::format(R"(<line x1="{0:.1f}" y1="{1:.0f}" x2="{0:.1f}" y2="{2:.0f}"/>)", ax.x(t), position.top, sec_bottom);
    ticks += fmt::format(R"(<text x="{:.1f}" y="{:.0f}" font-size="10" text-anchor="middle">{}</text>)", ax.x(t),
                         sec_bottom + 16, tick_label(t, step));
  }
  svg += "<g id=\"time_grid\" stroke=\"#eee\">" + grid + "</g>\n";
  svg += "<g id=\"time_axis\">" + ticks +
         fmt::format(R"(<text x="{:.1f}" y="{:.0f}" font-size="11" text-anchor="middle">time (s)</text>)",
                     (kLeft + kWidth - kRight) / 2, sec_bottom + 34) +
         "</g>\n";

  // Recoveries: the stretches the arm spent recovering, across every panel.
  int recovery = 0;
  std::map<int, int> recoveries_seen;  // per action: its recoveries drawn so far
  for (std::size_t i = 0; i < s.size();) {
    if (s[i].primitive != "(recovery)") {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j + 1 < s.size() && s[j + 1].primitive == "(recovery)") ++j;
    std::string cause;
    const int nth = recoveries_seen[s[i].action]++;  // which recovery of its action this is
    for (const ActionResult& a : result.actions)
      if (a.index == s[i].action && nth < static_cast<int>(a.recoveries.size())) cause = a.recoveries[nth].cause;
    svg += fmt::format(R"(<rect id="recovery_{}" x="{:.1f}" y="{:.0f}" width="{:.1f}" height="{:.0f}" fill="{}" opacity="0.25"><title>recovery: {}</title></rect>)"
                       "\n",
                       ++recovery, ax.x(s[i].t), position.top, std::max(1.0, ax.x(s[j].t) - ax.x(s[i].t)),
                       sec_bottom - position.top, kRecoveryColour, xml_escape(cause));
    i = j + 1;
  }

  // Action intervals and faults, named along the top in rows that never overlap.
  TopLabels top;
  for (const ActionResult& a : result.actions) {
    if (a.outcome == "not_run") continue;
    const double x0 = ax.x(a.t_start), x1 = ax.x(a.t_end);
    const std::string label = fmt::format("{} {} ({})", a.index, a.action, a.outcome);
    const double y = top.place(x0 + 3, label);
    svg += fmt::format(R"(<g id="action_{}"><line x1="{:.1f}" y1="{:.0f}" x2="{:.1f}" y2="{:.0f}" stroke="#666" stroke-dasharray="4 3"/>)"
                       R"(<line x1="{:.1f}" y1="{:.0f}" x2="{:.1f}" y2="{:.0f}" stroke="#666" stroke-dasharray="4 3"/>)"
                       R"(<text x="{:.1f}" y="{:.0f}" font-size="11">{}</text></g>)"
                       "\n",
                       a.index, x0, y + 3, x0, sec_bottom, x1, y + 3, x1, sec_bottom, x0 + 3, y, xml_escape(label));
  }
  for (std::size_t k = 0; k < result.faults.size(); ++k) {
    const AppliedFault& f = result.faults[k];
    const double x = ax.x(f.t);
    const std::string label = "fault: " + f.operation;
    const double y = top.place(x + 3, label);
    svg += fmt::format(R"(<g id="fault_{}"><line x1="{:.1f}" y1="{:.0f}" x2="{:.1f}" y2="{:.0f}" stroke="{}" stroke-width="1.5"/>)"
                       R"(<text x="{:.1f}" y="{:.0f}" font-size="11" fill="{}">{}</text></g>)"
                       "\n",
                       k + 1, x, y + 3, x, sec_bottom, kFaultColour, x + 3, y, kFaultColour, xml_escape(label));
  }

  frame(svg, position, "end effector", "m");
  legend(svg, "position", position.top - 8,
         {{Key::Mark::line, "#d62728", "x"}, {Key::Mark::line, "#2ca02c", "y"}, {Key::Mark::line, "#1f77b4", "z"},
          {Key::Mark::circle, "#333", "target of the running move (x, y, z)"}});
  line(svg, s, ax, position, "ee_x", "#d62728", [](const TraceSample& x) { return x.ee.position.x(); });
  line(svg, s, ax, position, "ee_y", "#2ca02c", [](const TraceSample& x) { return x.ee.position.y(); });
  line(svg, s, ax, position, "ee_z", "#1f77b4", [](const TraceSample& x) { return x.ee.position.z(); });
  {  // goal markers: where the running arm_move heads, where it changes
    std::string marks;
    bool had = false;
    Eigen::Vector3d last = Eigen::Vector3d::Zero();
    for (const TraceSample& x : s) {
      const bool same = x.goal && had && (last - *x.goal).norm() < 1e-6;
      had = x.goal.has_value();
      if (had) last = *x.goal;
      if (!x.goal || same) continue;
      for (int k = 0; k < 3; ++k)
        marks += fmt::format(R"(<circle cx="{:.1f}" cy="{:.1f}" r="3" fill="none" stroke="#333"/>)", ax.x(x.t),
                             position.y(std::clamp((*x.goal)(k), position.lo, position.hi)));
    }
    svg += "<g id=\"goal\">" + marks + "</g>\n";
  }

  frame(svg, tactile, "tactile", "N");
  const char* pad_colours[] = {"#1f77b4", "#aec7e8", "#ff7f0e", "#ffbb78", "#2ca02c", "#98df8a"};
  const std::size_t pads = s.front().tactile.size();
  std::vector<Key> pad_keys;
  for (std::size_t k = 0; k < pads; ++k) {
    line(svg, s, ax, tactile, fmt::format("tactile_{}", k), pad_colours[k % 6],
         [k](const TraceSample& x) { return k < x.tactile.size() ? x.tactile[k] : 0.0; });
    pad_keys.push_back({Key::Mark::line, pad_colours[k % 6], fmt::format("pad {}", k)});
  }
  if (pad_keys.empty()) pad_keys.push_back({Key::Mark::band, "#fff", "no tactile pads on this hand"});
  legend(svg, "tactile", tactile.top - 8, pad_keys);

  frame(svg, force, "force z", "N");
  legend(svg, "force", force.top - 8,
         {{Key::Mark::line, "#000", "external force along z"}, {Key::Mark::band, "#ffcccc", "contact_z on"}});
  {  // the contact_z flag, shaded where it is up
    std::string bands;
    for (std::size_t i = 0; i < s.size();) {
      if (!s[i].contact_z) {
        ++i;
        continue;
      }
      std::size_t j = i;
      while (j + 1 < s.size() && s[j + 1].contact_z) ++j;
      bands += fmt::format(R"(<rect x="{:.1f}" y="{}" width="{:.1f}" height="{}" fill="#ffcccc"/>)", ax.x(s[i].t), force.top,
                           std::max(1.0, ax.x(s[j].t) - ax.x(s[i].t)), force.height);
      i = j + 1;
    }
    svg += "<g id=\"contact_z\">" + bands + "</g>\n";
  }
  line(svg, s, ax, force, "force_z", "#000", [](const TraceSample& x) { return x.force.z(); });

  // The SEC: per action its rows, each sample coloured by the monitored relation, labelled with
  // the roles and the objects bound to them, and the column changes ticked.
  svg += fmt::format(R"(<text x="8" y="{:.1f}" font-size="12" font-weight="bold">SEC</text>)"
                     "\n",
                     sec_top + 12);
  legend(svg, "sec", sec_top - 8,
         {{Key::Mark::band, colour_of(Rel::T), "T touching"},
          {Key::Mark::band, colour_of(Rel::N), "N not touching"},
          {Key::Mark::band, colour_of(Rel::A), "A absent, or don't care"},
          {Key::Mark::tick, "#000", "SEC column change"},
          {Key::Mark::band, kRecoveryColour, "recovery"},
          {Key::Mark::tick, kFaultColour, "fault"}});
  double row_top = sec_top;
  for (const ActionResult& a : result.actions) {
    if (a.outcome == "not_run") continue;
    const double block_top = row_top;
    for (std::size_t r = 0; r < a.sec_expected.rows().size(); ++r) {
      const SecRow& row = a.sec_expected.rows()[r];
      const std::string oa = a.object(row.pair.a), ob = a.object(row.pair.b);
      const std::pair<std::string, std::string> key = relation_key(oa, ob);
      const bool dont_care = row.type() == RowType::dont_care;
      std::string cells;
      std::size_t i = 0;
      while (i < s.size() && s[i].t < a.t_start) ++i;
      while (i < s.size() && s[i].t <= a.t_end + 1e-9) {
        auto it = s[i].relations.find(key);
        const Rel rel = dont_care || it == s[i].relations.end() ? Rel::A : it->second;
        std::size_t j = i;
        while (j + 1 < s.size() && s[j + 1].t <= a.t_end + 1e-9) {
          auto jt = s[j + 1].relations.find(key);
          const Rel next = dont_care || jt == s[j + 1].relations.end() ? Rel::A : jt->second;
          if (next != rel) break;
          ++j;
        }
        cells += fmt::format(R"(<rect x="{:.1f}" y="{:.1f}" width="{:.1f}" height="{}" fill="{}"/>)", ax.x(s[i].t), row_top,
                             std::max(0.5, ax.x(j + 1 < s.size() ? s[j + 1].t : s[j].t) - ax.x(s[i].t)), row_h - 2,
                             colour_of(rel));
        i = j + 1;
      }
      const std::string label = fmt::format("{}, {} ({}, {})", role_name(row.pair.a), role_name(row.pair.b), oa, ob);
      svg += fmt::format(R"(<g id="sec_{}_{}"><title>{}: {}</title>{})"
                         R"(<text x="{}" y="{:.1f}" font-size="9" text-anchor="end">{}</text></g>)"
                         "\n",
                         a.index, r + 1, xml_escape(a.action), xml_escape(label), cells, kLeft - 4, row_top + 11,
                         xml_escape(label));
      row_top += row_h;
    }
    // The column changes: where the engine moved on to the next column of this action's SEC.
    std::string changes;
    for (std::size_t i = 1; i < s.size(); ++i) {
      if (s[i].action != a.index || s[i - 1].action != a.index || s[i].column == s[i - 1].column) continue;
      changes += fmt::format(R"(<line x1="{0:.1f}" y1="{1:.1f}" x2="{0:.1f}" y2="{2:.1f}"><title>column {3}</title></line>)",
                             ax.x(s[i].t), block_top - 2, row_top, s[i].column);
    }
    svg += fmt::format("<g id=\"sec_columns_{}\" stroke=\"#000\" stroke-width=\"1.5\">{}</g>\n", a.index, changes);
  }
  svg += "</svg>\n";
  return svg;
}

// ---------------------------------------------------------------- trajectory

namespace {

/// An object as the trajectory draws it: where it was first and last seen, and its colour.
struct DrawnObject {
  std::string name, colour;
  Eigen::Vector3d start, end;
  bool from_start = true;  ///< false: it appeared during the run (a cut piece)
};

std::vector<DrawnObject> drawn_objects(const Trace& trace) {
  const std::vector<TraceSample>& s = trace.samples();
  std::map<std::string, std::string> colour;
  for (const auto& [id, body] : trace.bodies())
    if (body.part == ViewBody::Part::object && !body.color.empty()) colour[body.name] = body.color;
  std::map<std::string, DrawnObject> out;
  for (const TraceSample& x : s) {
    for (const auto& [name, o] : x.objects) {
      if (name == "table") continue;
      auto [it, fresh] = out.try_emplace(name);
      if (fresh) {
        // A piece takes the colour of what it was cut from (its name starts with the whole's).
        std::string c = "#777777";
        for (const auto& [whole, col] : colour)
          if (name.rfind(whole, 0) == 0 && whole.size() <= name.size()) c = col;
        it->second = {name, c, o.position, o.position, &x == &s.front()};
      }
      it->second.end = o.position;
    }
  }
  std::vector<DrawnObject> list;
  for (auto& [name, o] : out) list.push_back(std::move(o));
  return list;
}

/// The table top's corners (world x, y), from the table body the simulation reported; empty
/// when there is none.
std::vector<Eigen::Vector2d> table_corners(const Trace& trace) {
  for (const auto& [id, body] : trace.bodies()) {
    if (body.part != ViewBody::Part::table || body.shapes.empty()) continue;
    for (const ViewPose& p : trace.samples().front().bodies) {
      if (p.id != id) continue;
      const ViewShape& box = body.shapes.front();
      std::vector<Eigen::Vector2d> out;
      for (const auto& [sx, sy] : {std::pair{-1, -1}, std::pair{1, -1}, std::pair{1, 1}, std::pair{-1, 1}}) {
        const Eigen::Vector3d local = box.position + box.orientation * Eigen::Vector3d(sx * box.size.x() / 2, sy * box.size.y() / 2, 0);
        out.push_back((p.position + p.orientation * local).head<2>());
      }
      return out;
    }
  }
  return {};
}

}  // namespace

std::string trajectory_svg(const Trace& trace, const RobotPlace& robot) {
  const std::vector<TraceSample>& s = trace.samples();
  if (s.empty()) throw std::invalid_argument("the trace is empty: nothing to plot");
  const std::vector<DrawnObject> objects = drawn_objects(trace);
  const std::vector<Eigen::Vector2d> table = table_corners(trace);
  const Eigen::Vector3d base = robot.base;

  // Fitted to everything drawn: the path, the objects, the table, the base and its reach.
  Eigen::Vector2d lo = base.head<2>(), hi = base.head<2>();
  double zmax = 0.1;
  auto extend = [&](const Eigen::Vector3d& p) {
    lo = lo.cwiseMin(p.head<2>());
    hi = hi.cwiseMax(p.head<2>());
    zmax = std::max(zmax, p.z());
  };
  for (const TraceSample& x : s) extend(x.ee.position);
  for (const DrawnObject& o : objects) {
    extend(o.start);
    extend(o.end);
  }
  for (const Eigen::Vector2d& c : table) extend({c.x(), c.y(), 0.0});
  if (robot.reach > 0) {
    extend(base + Eigen::Vector3d(robot.reach, robot.reach, 0));
    extend(base - Eigen::Vector3d(robot.reach, robot.reach, 0));
  }
  lo.array() -= 0.05;
  hi.array() += 0.05;
  zmax += 0.05;
  const double zmin = -0.05;

  const double margin_left = 70, margin_top = 40, gap = 70, margin_bottom = 60, margin_right = 30;
  const double scale = std::min(760 / (hi.x() - lo.x()), 560 / (hi.y() - lo.y()));  // px per m, both views
  const double plan_h = (hi.y() - lo.y()) * scale, side_top = margin_top + plan_h + gap;
  const double width = margin_left + (hi.x() - lo.x()) * scale + margin_right;
  const double height = side_top + (zmax - zmin) * scale + margin_bottom;
  auto X = [&](double x) { return margin_left + (x - lo.x()) * scale; };
  auto Y = [&](double y) { return margin_top + (hi.y() - y) * scale; };      // from above: y up
  auto Z = [&](double z) { return side_top + (zmax - z) * scale; };          // from the side: z up

  std::string svg = fmt::format(
      R"(<?xml version="1.0" encoding="UTF-8"?>)"
      "\n"
      R"(<svg xmlns="http://www.w3.org/2000/svg" width="{0:.0f}" height="{1:.0f}" viewBox="0 0 {0:.0f} {1:.0f}" font-family="sans-serif">)"
      "\n<title>end-effector trajectory, from above and from the side</title>\n"
      R"(<rect width="100%" height="100%" fill="white"/>)"
      "\n",
      width, height);

  // Axes in metres from the base, with round ticks and a light grid.
  const double step = nice_step(std::max(hi.x() - lo.x(), hi.y() - lo.y()), 12);
  std::string grid, labels;
  for (double k = std::ceil((lo.x() - base.x()) / step); k * step + base.x() <= hi.x() + 1e-9; ++k) {
    const double v = k * step, x = X(v + base.x());
    grid += fmt::format(R"(<line x1="{0:.1f}" y1="{1:.1f}" x2="{0:.1f}" y2="{2:.1f}"/><line x1="{0:.1f}" y1="{3:.1f}" x2="{0:.1f}" y2="{4:.1f}"/>)",
                        x, Y(hi.y()), Y(lo.y()), Z(zmax), Z(zmin));
    labels += fmt::format(R"(<text x="{0:.1f}" y="{1:.1f}" font-size="10" text-anchor="middle">{2}</text><text x="{0:.1f}" y="{3:.1f}" font-size="10" text-anchor="middle">{2}</text>)",
                          x, Y(lo.y()) + 14, tick_label(v, step), Z(zmin) + 14);
  }
  for (double k = std::ceil((lo.y() - base.y()) / step); k * step + base.y() <= hi.y() + 1e-9; ++k) {
    const double v = k * step;
    grid += fmt::format(R"(<line x1="{0:.1f}" y1="{1:.1f}" x2="{2:.1f}" y2="{1:.1f}"/>)", X(lo.x()), Y(v + base.y()), X(hi.x()));
    labels += fmt::format(R"(<text x="{:.1f}" y="{:.1f}" font-size="10" text-anchor="end">{}</text>)", X(lo.x()) - 4,
                          Y(v + base.y()) + 3, tick_label(v, step));
  }
  for (double k = std::ceil(zmin / step); k * step <= zmax + 1e-9; ++k) {
    const double v = k * step;
    grid += fmt::format(R"(<line x1="{0:.1f}" y1="{1:.1f}" x2="{2:.1f}" y2="{1:.1f}"/>)", X(lo.x()), Z(v), X(hi.x()));
    labels += fmt::format(R"(<text x="{:.1f}" y="{:.1f}" font-size="10" text-anchor="end">{}</text>)", X(lo.x()) - 4,
                          Z(v) + 3, tick_label(v, step));
  }
  svg += "<g id=\"grid\" stroke=\"#eee\">" + grid + "</g>\n<g id=\"ticks\">" + labels + "</g>\n";
  svg += fmt::format(R"(<rect x="{0:.1f}" y="{1:.1f}" width="{2:.1f}" height="{3:.1f}" fill="none" stroke="#999"/>)"
                     R"(<rect x="{0:.1f}" y="{4:.1f}" width="{2:.1f}" height="{5:.1f}" fill="none" stroke="#999"/>)"
                     "\n",
                     X(lo.x()), Y(hi.y()), (hi.x() - lo.x()) * scale, plan_h, Z(zmax), (zmax - zmin) * scale);
  svg += fmt::format(R"(<g id="axis_titles" font-size="11"><text x="{0:.1f}" y="{1:.1f}" font-weight="bold">from above</text>)"
                     R"(<text x="{0:.1f}" y="{2:.1f}" font-weight="bold">from the side</text>)"
                     R"(<text x="{3:.1f}" y="{4:.1f}" text-anchor="middle">x from the base (m)</text>)"
                     R"(<text x="{3:.1f}" y="{5:.1f}" text-anchor="middle">x from the base (m)</text>)"
                     R"svg(<text x="14" y="{6:.1f}" transform="rotate(-90 14 {6:.1f})" text-anchor="middle">y from the base (m)</text>)svg"
                     R"svg(<text x="14" y="{7:.1f}" transform="rotate(-90 14 {7:.1f})" text-anchor="middle">z (m)</text></g>)svg"
                     "\n",
                     X(lo.x()), Y(hi.y()) - 8, Z(zmax) - 8, (X(lo.x()) + X(hi.x())) / 2, Y(lo.y()) + 30, Z(zmin) + 30,
                     (Y(lo.y()) + Y(hi.y())) / 2, (Z(zmin) + Z(zmax)) / 2);

  LabelPlacer placer;
  // The table: its edges from above, its top from the side.
  if (!table.empty()) {
    std::string corners;
    double x0 = 1e9, x1 = -1e9;
    for (const Eigen::Vector2d& c : table) {
      corners += fmt::format("{:.1f},{:.1f} ", X(c.x()), Y(c.y()));
      x0 = std::min(x0, c.x());
      x1 = std::max(x1, c.x());
    }
    svg += fmt::format(R"(<g id="table"><polygon points="{}" fill="#f3ece8" stroke="#a1887f"/>)"
                       R"(<line x1="{:.1f}" y1="{:.1f}" x2="{:.1f}" y2="{:.1f}" stroke="#a1887f" stroke-width="2"/></g>)"
                       "\n",
                       corners, X(x0), Z(0), X(x1), Z(0));
  }
  // The robot's base and how far it reaches.
  svg += fmt::format(R"(<g id="base"><rect x="{:.1f}" y="{:.1f}" width="12" height="12" fill="#455a64"/>)"
                     R"(<rect x="{:.1f}" y="{:.1f}" width="12" height="12" fill="#455a64"/></g>)"
                     "\n",
                     X(base.x()) - 6, Y(base.y()) - 6, X(base.x()) - 6, Z(base.z()) - 6);
  placer.block(X(base.x()) - 6, Y(base.y()) - 6, X(base.x()) + 6, Y(base.y()) + 6);
  {
    const auto [lx, ly] = placer.place(X(base.x()), Y(base.y()), "base", 10);
    svg += fmt::format(R"(<text x="{:.1f}" y="{:.1f}" font-size="10">base</text>)"
                       "\n",
                       lx, ly);
  }
  if (robot.reach > 0) {
    svg += fmt::format(R"(<g id="reach"><circle cx="{:.1f}" cy="{:.1f}" r="{:.1f}" fill="none" stroke="#455a64" stroke-dasharray="6 4"/>)"
                       R"(<text x="{:.1f}" y="{:.1f}" font-size="10" fill="#455a64">reach {:.2f} m</text></g>)"
                       "\n",
                       X(base.x()), Y(base.y()), robot.reach * scale, X(base.x()) + 4,
                       Y(base.y()) - robot.reach * scale - 4, robot.reach);
  }

  // The end-effector's path in both views.
  std::string plan, side;
  for (std::size_t i = 0; i < s.size(); i += stride(s.size())) {
    const Eigen::Vector3d& p = s[i].ee.position;
    plan += fmt::format("{:.1f},{:.1f} ", X(p.x()), Y(p.y()));
    side += fmt::format("{:.1f},{:.1f} ", X(p.x()), Z(p.z()));
  }
  svg += fmt::format(R"(<polyline id="trajectory" fill="none" stroke="#1f77b4" stroke-width="1.3" points="{}"/>)"
                     R"(<polyline id="trajectory_side" fill="none" stroke="#1f77b4" stroke-width="1.3" points="{}"/>)"
                     "\n",
                     plan, side);

  // The objects: hollow where they started, filled where they ended, in their class's colour.
  for (const DrawnObject& o : objects) {
    for (const Eigen::Vector3d& p : {o.start, o.end}) {
      placer.block(X(p.x()) - 5, Y(p.y()) - 5, X(p.x()) + 5, Y(p.y()) + 5);
      placer.block(X(p.x()) - 5, Z(p.z()) - 5, X(p.x()) + 5, Z(p.z()) + 5);
    }
  }
  for (const DrawnObject& o : objects) {
    std::string g;
    auto mark = [&](const Eigen::Vector3d& p, bool filled, double vy) {
      g += fmt::format(R"(<circle cx="{:.1f}" cy="{:.1f}" r="5" fill="{}" stroke="{}" stroke-width="1.5"/>)", X(p.x()), vy,
                       filled ? o.colour : "white", o.colour);
    };
    if (o.from_start) {
      mark(o.start, false, Y(o.start.y()));
      mark(o.start, false, Z(o.start.z()));
    }
    mark(o.end, true, Y(o.end.y()));
    mark(o.end, true, Z(o.end.z()));
    const bool moved = o.from_start && (o.end - o.start).norm() > 0.02;
    const auto [lx, ly] = placer.place(X(o.start.x()), Y(o.start.y()), o.name, 10);
    g += fmt::format(R"(<text x="{:.1f}" y="{:.1f}" font-size="10">{}</text>)", lx, ly, xml_escape(o.name));
    if (moved) {
      const std::string end_label = o.name + " (end)";
      const auto [ex, ey] = placer.place(X(o.end.x()), Y(o.end.y()), end_label, 10);
      g += fmt::format(R"(<text x="{:.1f}" y="{:.1f}" font-size="10" fill="#555">{}</text>)", ex, ey, xml_escape(end_label));
    }
    svg += fmt::format("<g id=\"object_{}\">{}</g>\n", xml_escape(o.name), g);
  }
  svg += fmt::format(R"(<g id="legend" font-size="10"><circle cx="{0:.1f}" cy="{1:.1f}" r="5" fill="white" stroke="#555"/><text x="{2:.1f}" y="{3:.1f}">where an object started</text>)"
                     R"(<circle cx="{4:.1f}" cy="{1:.1f}" r="5" fill="#555"/><text x="{5:.1f}" y="{3:.1f}">where it ended</text>)"
                     R"(<line x1="{6:.1f}" y1="{1:.1f}" x2="{7:.1f}" y2="{1:.1f}" stroke="#1f77b4" stroke-width="2"/><text x="{8:.1f}" y="{3:.1f}">end effector</text></g>)"
                     "\n",
                     X(lo.x()) + 5, height - 14, X(lo.x()) + 14, height - 10, X(lo.x()) + 150, X(lo.x()) + 159,
                     X(lo.x()) + 250, X(lo.x()) + 266, X(lo.x()) + 270);
  svg += "</svg>\n";
  return svg;
}

void write(const Trace& trace, const TaskResult& result, const RobotPlace& robot, const std::filesystem::path& dir) {
  std::ofstream(dir / "timeline.svg") << timeline_svg(trace, result);
  std::ofstream(dir / "trajectory.svg") << trajectory_svg(trace, robot);
}

std::string render_png(const std::filesystem::path& svg, const std::filesystem::path& png, double scale) {
  GError* error = nullptr;
  RsvgHandle* handle = rsvg_handle_new_from_file(svg.c_str(), &error);
  if (!handle) {
    std::string why = error ? error->message : "librsvg could not read it";
    if (error) g_error_free(error);
    return why;
  }
  gdouble w = 0, h = 0;
  if (!rsvg_handle_get_intrinsic_size_in_pixels(handle, &w, &h)) w = h = 800;
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, static_cast<int>(std::ceil(w * scale)),
                                                        static_cast<int>(std::ceil(h * scale)));
  cairo_t* cr = cairo_create(surface);
  const RsvgRectangle viewport{0, 0, w * scale, h * scale};
  std::string why;
  if (!rsvg_handle_render_document(handle, cr, &viewport, &error)) {
    why = error ? error->message : "librsvg could not render it";
    if (error) g_error_free(error);
  }
  cairo_destroy(cr);
  if (why.empty() && cairo_surface_write_to_png(surface, png.c_str()) != CAIRO_STATUS_SUCCESS)
    why = "cannot write " + png.string();
  cairo_surface_destroy(surface);
  g_object_unref(handle);
  return why;
}

}  // namespace lam::plots
