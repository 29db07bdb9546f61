#include "plots.hpp"
#include "xml_escape.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <stdexcept>

#include <fmt/format.h>

namespace lam::plots {

namespace {

constexpr double kWidth = 1300, kLeft = 170, kRight = 20;
constexpr std::size_t kMaxPoints = 2000;  // per series: enough for the eye, small files

/// Maps time to x across the plot's width.
struct TimeAxis {
  double t0 = 0, t1 = 1;
  double x(double t) const { return kLeft + (t - t0) / (t1 - t0) * (kWidth - kLeft - kRight); }
};

/// A panel: a band of the figure with its own value range.
struct Panel {
  double top, height, lo, hi;
  double y(double v) const { return top + height - (v - lo) / (hi - lo) * height; }
};

std::size_t stride(std::size_t n) { return std::max<std::size_t>(1, n / kMaxPoints); }

void frame(std::string& svg, const Panel& p, const std::string& title, const std::string& unit) {
  svg += fmt::format(R"(<rect x="{}" y="{}" width="{}" height="{}" fill="none" stroke="#999"/>)"
                     "\n",
                     kLeft, p.top, kWidth - kLeft - kRight, p.height);
  svg += fmt::format(R"(<text x="8" y="{:.1f}" font-size="12" font-weight="bold">{}</text>)"
                     "\n",
                     p.top + 14, tools::xml_escape(title));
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

void legend(std::string& svg, const Panel& p, int slot, const std::string& label, const std::string& colour) {
  const double x = kWidth - kRight - 90.0 * (slot + 1);
  svg += fmt::format(R"(<line x1="{}" y1="{:.1f}" x2="{}" y2="{:.1f}" stroke="{}" stroke-width="2"/>)"
                     R"(<text x="{}" y="{:.1f}" font-size="10">{}</text>)"
                     "\n",
                     x, p.top + 10, x + 16, p.top + 10, colour, x + 20, p.top + 13, tools::xml_escape(label));
}

std::string colour_of(Rel r) {
  switch (r) {
    case Rel::T: return "#1f5fbf";  // blue: touching
    case Rel::N: return "#f2c12e";  // yellow: not touching
    default: return "#b0b0b0";      // grey: absent or don't care
  }
}

}  // namespace

std::string timeline_svg(const Trace& trace, const TaskResult& result) {
  const std::vector<TraceSample>& s = trace.samples();
  if (s.empty()) throw std::invalid_argument("the trace is empty: nothing to plot");
  TimeAxis ax{s.front().t, std::max(s.back().t, s.front().t + 1e-3)};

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

  const Panel position{40, 170, pmin - 0.02, pmax + 0.02};
  const Panel tactile{position.top + position.height + 30, 110, 0.0, tmax * 1.1};
  const Panel force{tactile.top + tactile.height + 30, 110, fmin - 1.0, fmax * 1.1 + 1.0};
  const double sec_top = force.top + force.height + 40, row_h = 16;
  const double height = sec_top + row_h * static_cast<double>(std::max<std::size_t>(sec_rows, 1)) + 50;

  std::string svg = fmt::format(
      R"(<?xml version="1.0" encoding="UTF-8"?>)"
      "\n"
      R"(<svg xmlns="http://www.w3.org/2000/svg" width="{}" height="{:.0f}" viewBox="0 0 {} {:.0f}" font-family="sans-serif">)"
      "\n"
      R"(<title>{}: end effector, tactile, force and SEC over time</title>)"
      "\n"
      R"(<rect width="100%" height="100%" fill="white"/>)"
      "\n",
      kWidth, height, kWidth, height, tools::xml_escape(result.task));

  // Action intervals, behind everything.
  for (const ActionResult& a : result.actions) {
    if (a.outcome == "not_run") continue;
    const double x0 = ax.x(a.t_start), x1 = ax.x(a.t_end);
    svg += fmt::format(R"(<g id="action_{}"><line x1="{:.1f}" y1="30" x2="{:.1f}" y2="{:.0f}" stroke="#666" stroke-dasharray="4 3"/>)"
                       R"(<text x="{:.1f}" y="24" font-size="11">{} {} ({})</text></g>)"
                       "\n",
                       a.index, x0, x0, height - 30, x0 + 3, a.index, tools::xml_escape(a.action), tools::xml_escape(a.outcome));
    svg += fmt::format(R"(<line x1="{:.1f}" y1="30" x2="{:.1f}" y2="{:.0f}" stroke="#666" stroke-dasharray="4 3"/>)"
                       "\n",
                       x1, x1, height - 30);
  }

  frame(svg, position, "end effector", "m");
  line(svg, s, ax, position, "ee_x", "#d62728", [](const TraceSample& x) { return x.ee.position.x(); });
  line(svg, s, ax, position, "ee_y", "#2ca02c", [](const TraceSample& x) { return x.ee.position.y(); });
  line(svg, s, ax, position, "ee_z", "#1f77b4", [](const TraceSample& x) { return x.ee.position.z(); });
  legend(svg, position, 0, "z", "#1f77b4");
  legend(svg, position, 1, "y", "#2ca02c");
  legend(svg, position, 2, "x", "#d62728");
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
  for (std::size_t k = 0; k < pads; ++k)
    line(svg, s, ax, tactile, fmt::format("tactile_{}", k), pad_colours[k % 6],
         [k](const TraceSample& x) { return k < x.tactile.size() ? x.tactile[k] : 0.0; });

  frame(svg, force, "force z", "N");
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

  // The SEC: per action its rows, each sample coloured by the monitored relation.
  svg += fmt::format(R"(<text x="8" y="{:.1f}" font-size="12" font-weight="bold">SEC</text>)"
                     R"(<text x="{}" y="{:.1f}" font-size="10">blue T, yellow N, grey A or don't care</text>)"
                     "\n",
                     sec_top - 8, kLeft, sec_top - 8);
  double row_top = sec_top;
  for (const ActionResult& a : result.actions) {
    if (a.outcome == "not_run") continue;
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
      svg += fmt::format(R"(<g id="sec_{}_{}"><title>{}: {}, {} ({}, {})</title>{})"
                         R"(<text x="{}" y="{:.1f}" font-size="9" text-anchor="end">{}, {}</text></g>)"
                         "\n",
                         a.index, r + 1, tools::xml_escape(a.action), role_name(row.pair.a), role_name(row.pair.b), tools::xml_escape(oa),
                         tools::xml_escape(ob), cells, kLeft - 4, row_top + 11, role_name(row.pair.a), role_name(row.pair.b));
      row_top += row_h;
    }
  }

  // The time axis.
  const double axis_y = height - 25;
  for (double t = std::ceil(ax.t0); t <= ax.t1 + 1e-9; t += ax.t1 - ax.t0 > 60 ? 10.0 : 5.0)
    svg += fmt::format(R"(<text x="{:.1f}" y="{:.0f}" font-size="10" text-anchor="middle">{:.0f} s</text>)"
                       "\n",
                       ax.x(t), axis_y + 12, t);
  svg += "</svg>\n";
  return svg;
}

std::string trajectory_svg(const Trace& trace) {
  const std::vector<TraceSample>& s = trace.samples();
  if (s.empty()) throw std::invalid_argument("the trace is empty: nothing to plot");
  // Isometric: x to the lower left, y to the lower right, z up.
  auto project = [](const Eigen::Vector3d& p) {
    return Eigen::Vector2d((p.y() - p.x()) * std::cos(M_PI / 6), -(p.z() + (p.x() + p.y()) * std::sin(M_PI / 6)));
  };
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e9), hi = Eigen::Vector2d::Constant(-1e9);
  auto extend = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector2d q = project(p);
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  };
  for (const TraceSample& x : s) {
    extend(x.ee.position);
    extend({std::floor(x.ee.position.x() * 10) / 10, std::floor(x.ee.position.y() * 10) / 10, 0.0});
    extend({std::ceil(x.ee.position.x() * 10) / 10, std::ceil(x.ee.position.y() * 10) / 10, 0.0});
    extend({std::floor(x.ee.position.x() * 10) / 10, std::ceil(x.ee.position.y() * 10) / 10, 0.0});
    extend({std::ceil(x.ee.position.x() * 10) / 10, std::floor(x.ee.position.y() * 10) / 10, 0.0});
    for (const auto& [name, o] : x.objects)
      if (name != "table") extend(o.position);
  }
  const double size = 700, margin = 50;
  const double scale = (size - 2 * margin) / std::max({hi.x() - lo.x(), hi.y() - lo.y(), 1e-3});
  auto px = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector2d q = project(p);
    return Eigen::Vector2d(margin + (q.x() - lo.x()) * scale, margin + (q.y() - lo.y()) * scale);
  };
  std::string svg = fmt::format(
      R"(<?xml version="1.0" encoding="UTF-8"?>)"
      "\n"
      R"(<svg xmlns="http://www.w3.org/2000/svg" width="{0}" height="{0}" viewBox="0 0 {0} {0}" font-family="sans-serif">)"
      "\n<title>end-effector trajectory</title>\n"
      R"(<rect width="100%" height="100%" fill="white"/>)"
      "\n",
      size);
  // The table top (z = 0) as a 10 cm grid under the scene, and the axes at its corner.
  Eigen::Vector2d xy_lo = Eigen::Vector2d::Constant(1e9), xy_hi = Eigen::Vector2d::Constant(-1e9);
  for (const TraceSample& x : s) {
    xy_lo = xy_lo.cwiseMin(x.ee.position.head<2>());
    xy_hi = xy_hi.cwiseMax(x.ee.position.head<2>());
  }
  xy_lo = (xy_lo.array() * 10.0).floor() / 10.0;
  xy_hi = (xy_hi.array() * 10.0).ceil() / 10.0;
  std::string grid;
  for (double gx = xy_lo.x(); gx <= xy_hi.x() + 1e-9; gx += 0.1) {
    const Eigen::Vector2d a = px({gx, xy_lo.y(), 0.0}), b = px({gx, xy_hi.y(), 0.0});
    grid += fmt::format(R"(<line x1="{:.1f}" y1="{:.1f}" x2="{:.1f}" y2="{:.1f}"/>)", a.x(), a.y(), b.x(), b.y());
  }
  for (double gy = xy_lo.y(); gy <= xy_hi.y() + 1e-9; gy += 0.1) {
    const Eigen::Vector2d a = px({xy_lo.x(), gy, 0.0}), b = px({xy_hi.x(), gy, 0.0});
    grid += fmt::format(R"(<line x1="{:.1f}" y1="{:.1f}" x2="{:.1f}" y2="{:.1f}"/>)", a.x(), a.y(), b.x(), b.y());
  }
  svg += "<g id=\"table\" stroke=\"#ddd\">" + grid + "</g>\n";
  const Eigen::Vector3d origin(xy_lo.x(), xy_lo.y(), 0.0);
  const char* names[] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector2d a = px(origin), b = px(origin + 0.1 * Eigen::Vector3d::Unit(k));
    svg += fmt::format(R"(<line x1="{:.1f}" y1="{:.1f}" x2="{:.1f}" y2="{:.1f}" stroke="#555" stroke-width="2"/><text x="{:.1f}" y="{:.1f}" font-size="11">{} 10 cm</text>)"
                       "\n",
                       a.x(), a.y(), b.x(), b.y(), b.x() + 3, b.y(), names[k]);
  }
  std::string points;
  for (std::size_t i = 0; i < s.size(); i += stride(s.size())) {
    const Eigen::Vector2d p = px(s[i].ee.position);
    points += fmt::format("{:.1f},{:.1f} ", p.x(), p.y());
  }
  svg += fmt::format(R"(<polyline id="trajectory" fill="none" stroke="#1f77b4" stroke-width="1.5" points="{}"/>)"
                     "\n",
                     points);
  for (const auto& [name, first] : s.front().objects) {
    if (name == "table") continue;
    const Eigen::Vector2d a = px(first.position);
    std::string end;
    if (auto it = s.back().objects.find(name); it != s.back().objects.end()) {
      const Eigen::Vector2d b = px(it->second.position);
      end = fmt::format(R"(<circle cx="{:.1f}" cy="{:.1f}" r="5" fill="#d62728"/><text x="{:.1f}" y="{:.1f}" font-size="10" fill="#d62728">{} (end)</text>)",
                        b.x(), b.y(), b.x() + 7, b.y() + 12, tools::xml_escape(name));
    }
    svg += fmt::format(R"(<g id="object_{}"><circle cx="{:.1f}" cy="{:.1f}" r="5" fill="none" stroke="#d62728"/>{})"
                       R"(<text x="{:.1f}" y="{:.1f}" font-size="11">{}</text></g>)"
                       "\n",
                       tools::xml_escape(name), a.x(), a.y(), end, a.x() + 7, a.y() - 4, tools::xml_escape(name));
  }
  svg += "</svg>\n";
  return svg;
}

void write(const Trace& trace, const TaskResult& result, const std::filesystem::path& dir) {
  std::ofstream(dir / "timeline.svg") << timeline_svg(trace, result);
  std::ofstream(dir / "trajectory.svg") << trajectory_svg(trace);
}

}  // namespace lam::plots
