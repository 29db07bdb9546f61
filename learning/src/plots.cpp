#include "lam/learning/plots.hpp"

#include <algorithm>

#include <fmt/format.h>

namespace lam::learning {

namespace {

constexpr double kWidth = 960, kLeft = 70, kRight = 20, kPanel = 150, kGap = 40;
const char* kColours[] = {"#4e79a7", "#f28e2b", "#59a14f", "#e15759", "#76b7b2", "#edc948", "#b07aa1"};

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else out += c;
  }
  return out;
}

struct Axis {
  double t0, t1;
  double x(double t) const { return kLeft + (t - t0) / std::max(t1 - t0, 1e-9) * (kWidth - kLeft - kRight); }
};

/// One panel: a speed against its threshold, the motions shaded, their parts as coloured bands.
std::string speed_panel(const SegmentationTrace& s, const Axis& ax, double top, const std::string& title) {
  std::string out = fmt::format("<text x='{}' y='{}' font-size='13'>{}</text>\n", kLeft, top - 6, escape(title));
  out += fmt::format("<rect x='{}' y='{}' width='{}' height='{}' fill='none' stroke='#888'/>\n", kLeft, top,
                     kWidth - kLeft - kRight, kPanel);
  if (s.t.empty()) return out;
  const double peak = std::max(s.threshold * 2, *std::max_element(s.speed.begin(), s.speed.end()));
  auto y = [&](double v) { return top + kPanel - v / peak * kPanel; };
  for (const Segment& m : s.motions)
    out += fmt::format("<rect class='motion' x='{:.1f}' y='{}' width='{:.1f}' height='{}' fill='#eee'/>\n", ax.x(s.t[m.begin]),
                       top, ax.x(s.t[m.end]) - ax.x(s.t[m.begin]), kPanel);
  for (std::size_t k = 0; k < s.parts.size(); ++k) {
    const Segment& p = s.parts[k];
    out += fmt::format("<rect class='part' x='{:.1f}' y='{}' width='{:.1f}' height='8' fill='{}'/>\n", ax.x(s.t[p.begin]),
                       top + kPanel - 8, std::max(1.0, ax.x(s.t[p.end]) - ax.x(s.t[p.begin])), kColours[k % 7]);
  }
  std::string points;
  for (std::size_t i = 0; i < s.t.size(); ++i) points += fmt::format("{:.1f},{:.1f} ", ax.x(s.t[i]), y(s.speed[i]));
  out += fmt::format("<polyline points='{}' fill='none' stroke='#222' stroke-width='1'/>\n", points);
  out += fmt::format("<line x1='{}' x2='{}' y1='{:.1f}' y2='{:.1f}' stroke='#c00' stroke-dasharray='4 3'/>\n", kLeft,
                     kWidth - kRight, y(s.threshold), y(s.threshold));
  out += fmt::format("<text x='{}' y='{:.1f}' font-size='10' text-anchor='end'>{:.3g}</text>\n", kLeft - 4, y(s.threshold) + 3,
                     s.threshold);
  out += fmt::format("<text x='{}' y='{:.1f}' font-size='10' text-anchor='end'>{:.3g}</text>\n", kLeft - 4, top + 8, peak);
  return out;
}

}  // namespace

std::string segmentation_svg(const Demonstration& d) {
  const SegmentationTrace& arm = d.arm_segmentation;
  const double t0 = arm.t.empty() ? 0.0 : arm.t.front(), t1 = arm.t.empty() ? 1.0 : arm.t.back();
  const Axis ax{t0, t1};
  const double height = 3 * (kPanel + kGap) + 40;
  std::string out = fmt::format("<svg xmlns='http://www.w3.org/2000/svg' width='{}' height='{}' font-family='sans-serif'>\n",
                                kWidth, height);
  out += fmt::format("<title>Segmentation of {}</title>\n", escape(d.path.string()));
  out += speed_panel(arm, ax, kGap, "end effector speed (m/s), threshold dashed; motions grey, their parts coloured");
  out += speed_panel(d.hand_segmentation, ax, kGap + kPanel + kGap,
                     "hand joint speed (of the largest joint range per second); motions and parts");
  // The primitives found, arm above hand, over the SEC's columns.
  const double top = kGap + 2 * (kPanel + kGap);
  out += fmt::format("<text x='{}' y='{}' font-size='13'>primitives found, by SEC column</text>\n", kLeft, top - 6);
  for (std::size_t c = 0; c < d.column_start.size(); ++c) {
    const double x = ax.x(d.column_start[c]);
    out += fmt::format("<line class='column' x1='{0:.1f}' x2='{0:.1f}' y1='{1}' y2='{2}' stroke='#999' stroke-dasharray='2 3'/>\n",
                       x, kGap, top + kPanel);
    out += fmt::format("<text x='{:.1f}' y='{}' font-size='11'>{}</text>\n", x + 3, top + kPanel + 14, c + 1);
  }
  for (std::size_t k = 0; k < d.primitives.size(); ++k) {
    const LearnedPrimitive& p = d.primitives[k];
    const bool hand = p.type == PrimitiveType::hand_preshape || p.type == PrimitiveType::hand_grasp ||
                      p.type == PrimitiveType::hand_release;
    const double y = top + (hand ? kPanel / 2 + 10 : 10) + static_cast<double>(k % 3) * 16;
    const double x0 = ax.x(p.t_start), x1 = std::max(ax.x(p.t_end), x0 + 2);
    out += fmt::format("<rect class='primitive' x='{:.1f}' y='{:.1f}' width='{:.1f}' height='12' fill='{}' opacity='0.8'/>\n", x0,
                       y, x1 - x0, kColours[k % 7]);
    out += fmt::format("<text x='{:.1f}' y='{:.1f}' font-size='10'>{}</text>\n", x0 + 2, y + 10, escape(p.kind()));
  }
  out += fmt::format("<text x='{}' y='{}' font-size='11' text-anchor='middle'>time (s), {:.1f} to {:.1f}</text>\n",
                     kWidth / 2, height - 6, t0, t1);
  return out + "</svg>\n";
}

std::string measures_svg(const Demonstration& d) {
  std::vector<const LearnedPrimitive*> moves;
  for (const LearnedPrimitive& p : d.primitives)
    if (p.type == PrimitiveType::arm_move && !p.candidates.empty()) moves.push_back(&p);
  std::vector<std::string> roles;
  for (const LearnedPrimitive* p : moves)
    for (const std::string& r : p->candidates)
      if (std::find(roles.begin(), roles.end(), r) == roles.end()) roles.push_back(r);
  const double group = std::max(90.0, 14.0 * static_cast<double>(roles.size()) + 30);
  const double width = std::max(kWidth, kLeft + kRight + group * static_cast<double>(moves.size()));
  const double height = 3 * (kPanel + kGap) + 60;
  std::string out = fmt::format("<svg xmlns='http://www.w3.org/2000/svg' width='{}' height='{}' font-family='sans-serif'>\n",
                                width, height);
  out += fmt::format("<title>Target measures of {}</title>\n", escape(d.path.string()));
  const char* names[] = {"direction measure (eq. 3.6)", "distance measure, m (eq. 3.8)",
                         "combined measure (eq. 3.9); the lowest is the target"};
  for (int panel = 0; panel < 3; ++panel) {
    const double top = kGap + panel * (kPanel + kGap);
    out += fmt::format("<text x='{}' y='{}' font-size='13'>{}</text>\n", kLeft, top - 6, names[panel]);
    out += fmt::format("<rect x='{}' y='{}' width='{}' height='{}' fill='none' stroke='#888'/>\n", kLeft, top,
                       width - kLeft - kRight, kPanel);
    double peak = 1e-9;
    for (const LearnedPrimitive* p : moves) {
      const auto& v = panel == 0 ? p->measures.direction : panel == 1 ? p->measures.distance : p->measures.combined;
      for (double x : v) peak = std::max(peak, x);
    }
    for (std::size_t k = 0; k < moves.size(); ++k) {
      const LearnedPrimitive& p = *moves[k];
      const auto& v = panel == 0 ? p.measures.direction : panel == 1 ? p.measures.distance : p.measures.combined;
      for (std::size_t j = 0; j < v.size() && j < p.candidates.size(); ++j) {
        const auto role = std::find(roles.begin(), roles.end(), p.candidates[j]) - roles.begin();
        const double h = v[j] / peak * (kPanel - 10);
        const bool chosen = panel == 2 && static_cast<int>(j) == p.measures.best && p.target != "free";
        out += fmt::format("<rect class='measure' x='{:.1f}' y='{:.1f}' width='12' height='{:.1f}' fill='{}' stroke='{}'/>\n",
                           kLeft + 8 + group * static_cast<double>(k) + 14.0 * static_cast<double>(role), top + kPanel - h, h,
                           kColours[role % 7], chosen ? "#000" : "none");
      }
      if (panel == 2)
        out += fmt::format("<text x='{:.1f}' y='{}' font-size='10'>{}: {}</text>\n", kLeft + 8 + group * static_cast<double>(k),
                           top + kPanel + 14, k + 1, escape(p.target));
    }
  }
  double x = kLeft;
  for (std::size_t r = 0; r < roles.size(); ++r, x += 110)
    out += fmt::format("<rect x='{:.1f}' y='{}' width='10' height='10' fill='{}'/><text x='{:.1f}' y='{}' font-size='11'>{}</text>\n",
                       x, height - 20, kColours[r % 7], x + 14, height - 11, escape(roles[r]));
  return out + "</svg>\n";
}

}  // namespace lam::learning
