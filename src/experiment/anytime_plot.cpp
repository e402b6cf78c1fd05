#include "anytime_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "picture_surface.h"

namespace rrt_replanner::experiment {
namespace {

constexpr double kWidth = 960, kHeight = 600;
constexpr double kLeft = 80, kRight = 230, kTop = 50, kBottom = 70;  // px around the axes

struct Colour {
  double r, g, b;
};
constexpr Colour kPalette[] = {{0.85, 0.10, 0.10}, {0.10, 0.35, 0.80}, {0.10, 0.60, 0.20},
                               {0.60, 0.20, 0.70}, {0.95, 0.55, 0.05}, {0.00, 0.60, 0.65},
                               {0.55, 0.35, 0.15}, {0.90, 0.30, 0.65}, {0.00, 0.00, 0.00},
                               {0.60, 0.65, 0.10}, {0.20, 0.20, 0.45}, {0.35, 0.75, 0.95}};

// Data to pixels: time on a log axis, cost linear.
struct Axes {
  double log_t0, log_t1, cost0, cost1;

  double x(const double time_ms) const {
    return kLeft + (std::log10(time_ms) - log_t0) / (log_t1 - log_t0) * (kWidth - kLeft - kRight);
  }
  double y(const double cost) const {
    return kHeight - kBottom - (cost - cost0) / (cost1 - cost0) * (kHeight - kTop - kBottom);
  }
};

// The cost range: from just below the optimum (and the cheapest median) to the dearest median,
// at most three times the optimum (a first RRT path can be far dearer; the plot is clipped).
Axes axesOf(const AnytimePlot& plot) {
  double lowest = plot.achievable, highest = 1.05 * plot.achievable;
  for (const AnytimeCurve& curve : plot.curves) {
    for (const double c : curve.costs) {
      if (std::isfinite(c)) lowest = std::min(lowest, c), highest = std::max(highest, c);
    }
  }
  highest = std::min(highest, 3.0 * plot.achievable);
  const double pad = 0.03 * (highest - lowest);
  const std::vector<double>& times = plot.curves.front().times_ms;
  return Axes{std::log10(times.front()), std::log10(times.back()), lowest - pad, highest + pad};
}

void text(cairo_t* cr, const double x, const double y, const std::string& s, const double align) {
  cairo_text_extents_t extents;
  cairo_text_extents(cr, s.c_str(), &extents);
  cairo_move_to(cr, x - align * extents.width, y);
  cairo_show_text(cr, s.c_str());
}

std::string format(const char* pattern, const double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), pattern, value);
  return buffer;
}

// A step of 1, 2 or 5 times a power of ten giving about six ticks over `range`.
double tickStep(const double range) {
  const double raw = range / 6.0;
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double m : {1.0, 2.0, 5.0}) {
    if (m * decade >= raw) return m * decade;
  }
  return 10.0 * decade;
}

void drawFrame(cairo_t* cr, const Axes& axes, const std::string& title) {
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 1);
  cairo_rectangle(cr, kLeft, kTop, kWidth - kLeft - kRight, kHeight - kTop - kBottom);
  cairo_stroke(cr);
  cairo_set_font_size(cr, 12);
  for (int decade = static_cast<int>(std::ceil(axes.log_t0 - 1e-9)); decade <= axes.log_t1 + 1e-9;
       ++decade) {
    for (int m = 1; m <= 9; ++m) {
      const double t = m * std::pow(10.0, decade);
      if (std::log10(t) > axes.log_t1 + 1e-9) break;
      const double x = axes.x(t), length = m == 1 ? 8 : 4;
      cairo_move_to(cr, x, kHeight - kBottom);
      cairo_line_to(cr, x, kHeight - kBottom - length);
      if (m == 1) text(cr, x, kHeight - kBottom + 18, format("%g", t), 0.5);
    }
  }
  const double step = tickStep(axes.cost1 - axes.cost0);
  for (double c = std::ceil(axes.cost0 / step) * step; c <= axes.cost1; c += step) {
    cairo_move_to(cr, kLeft, axes.y(c));
    cairo_line_to(cr, kLeft + 8, axes.y(c));
    text(cr, kLeft - 6, axes.y(c) + 4, format("%g", c), 1.0);
  }
  cairo_stroke(cr);
  cairo_set_font_size(cr, 14);
  text(cr, 0.5 * (kWidth - kRight + kLeft), kHeight - 25, "time (ms, log scale)", 0.5);
  text(cr, 0.5 * (kWidth - kRight + kLeft), kTop - 18, title, 0.5);
  cairo_save(cr);
  cairo_translate(cr, 28, 0.5 * (kHeight - kBottom + kTop));
  cairo_rotate(cr, -M_PI / 2);
  text(cr, 0, 0, "median best path length (m)", 0.5);
  cairo_restore(cr);
}

// A horizontal line across the axes.
void drawLevel(cairo_t* cr, const Axes& axes, const double cost, const bool dashed) {
  const double dash[] = {6, 4};
  cairo_set_dash(cr, dash, dashed ? 2 : 0, 0);
  cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
  cairo_set_line_width(cr, 1);
  cairo_move_to(cr, kLeft, axes.y(cost));
  cairo_line_to(cr, kWidth - kRight, axes.y(cost));
  cairo_stroke(cr);
  cairo_set_dash(cr, nullptr, 0, 0);
}

// The median as steps: it holds until the next time, where it falls.
void drawCurve(cairo_t* cr, const Axes& axes, const AnytimeCurve& curve, const Colour& colour) {
  cairo_save(cr);
  cairo_rectangle(cr, kLeft, kTop, kWidth - kLeft - kRight, kHeight - kTop - kBottom);
  cairo_clip(cr);
  const double dash[] = {8, 4};
  cairo_set_dash(cr, dash, curve.ompl ? 2 : 0, 0);
  cairo_set_source_rgb(cr, colour.r, colour.g, colour.b);
  cairo_set_line_width(cr, 2);
  bool started = false;
  for (size_t i = 0; i < curve.costs.size(); ++i) {
    if (!std::isfinite(curve.costs[i])) continue;
    const double x = axes.x(curve.times_ms[i]), y = axes.y(curve.costs[i]);
    if (started) cairo_line_to(cr, x, axes.y(curve.costs[i - 1]));
    started ? cairo_line_to(cr, x, y) : cairo_move_to(cr, x, y);
    started = true;
  }
  cairo_stroke(cr);
  cairo_restore(cr);
}

void drawLegend(cairo_t* cr, const AnytimePlot& plot) {
  const double x = kWidth - kRight + 15;
  double y = kTop + 10;
  cairo_set_font_size(cr, 13);
  for (size_t i = 0; i < plot.curves.size(); ++i) {
    const Colour& c = kPalette[i % std::size(kPalette)];
    const double dash[] = {8, 4};
    cairo_set_dash(cr, dash, plot.curves[i].ompl ? 2 : 0, 0);
    cairo_set_source_rgb(cr, c.r, c.g, c.b);
    cairo_set_line_width(cr, 2);
    cairo_move_to(cr, x, y - 4);
    cairo_line_to(cr, x + 30, y - 4);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
    cairo_set_source_rgb(cr, 0, 0, 0);
    text(cr, x + 38, y, (plot.curves[i].ompl ? "OMPL " : "") + plot.curves[i].planner, 0.0);
    y += 20;
  }
  cairo_set_source_rgb(cr, 0, 0, 0);
  text(cr, x, y + 10, "solid grey: achievable optimum", 0.0);
  text(cr, x, y + 30, format("dashed grey: %.2fx of it", anytimeLevels().back()), 0.0);
}

}  // namespace

void drawAnytimePlot(const AnytimePlot& plot, const std::string& file) {
  const Surface surface = createSurface(file, kWidth, kHeight);
  const Context context(cairo_create(surface.get()));
  cairo_t* cr = context.get();
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  if (!plot.curves.empty() && std::isfinite(plot.achievable)) {
    const Axes axes = axesOf(plot);
    drawFrame(cr, axes, plot.title);
    drawLevel(cr, axes, plot.achievable, false);
    drawLevel(cr, axes, anytimeLevels().back() * plot.achievable, true);
    for (size_t i = 0; i < plot.curves.size(); ++i) {
      drawCurve(cr, axes, plot.curves[i], kPalette[i % std::size(kPalette)]);
    }
    drawLegend(cr, plot);
  }
  writeSurface(surface.get(), file);
}

}  // namespace rrt_replanner::experiment
