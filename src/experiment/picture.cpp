#include "picture.h"

#include <cmath>

namespace rrt_replanner::experiment {
namespace {

constexpr double kPixelsPerMetre = 24.0;
constexpr double kBorder = 30.0;   // px around the arena
constexpr double kLegend = 300.0;  // px to the right for the legend

void box(cairo_t* cr, const OrientedBox& b) {
  cairo_save(cr);
  cairo_translate(cr, b.center.x, b.center.y);
  cairo_rotate(cr, b.center.yaw);
  cairo_rectangle(cr, -0.5 * b.size_x, -0.5 * b.size_y, b.size_x, b.size_y);
  cairo_restore(cr);
}

void footprintAt(cairo_t* cr, const Footprint& f, const Pose2& p) {
  cairo_save(cr);
  cairo_translate(cr, p.x, p.y);
  cairo_rotate(cr, p.yaw);
  cairo_rectangle(cr, f.min_x, f.min_y, f.length(), f.width());
  cairo_restore(cr);
}

// The layers below are drawn in world coordinates (metres); `pixel`: one pixel in metres.

void drawObstacles(cairo_t* cr, const World& world) {
  cairo_set_source_rgb(cr, 0.35, 0.35, 0.35);
  for (const OrientedBox& wall : world.walls()) box(cr, wall);
  cairo_fill(cr);
  cairo_set_source_rgb(cr, 0.55, 0.42, 0.30);
  for (const OrientedBox& block : world.blocks) box(cr, block);
  cairo_fill(cr);
}

void drawTree(cairo_t* cr, const Tree& tree, const double pixel) {
  cairo_set_source_rgba(cr, 0.2, 0.4, 0.8, 0.45);
  cairo_set_line_width(cr, 0.8 * pixel);
  for (int i = 1; i < tree.size(); ++i) {
    const Pose2& a = tree.node(tree.node(i).parent).pose;
    const Pose2& b = tree.node(i).pose;
    cairo_move_to(cr, a.x, a.y);
    cairo_line_to(cr, b.x, b.y);
  }
  cairo_stroke(cr);
}

// Dashed.
void drawReference(cairo_t* cr, const std::vector<Point2>& reference, const double pixel) {
  const double dash[] = {6 * pixel, 4 * pixel};
  cairo_set_dash(cr, dash, 2, 0);
  cairo_set_source_rgb(cr, 0.1, 0.6, 0.2);
  cairo_set_line_width(cr, 2 * pixel);
  cairo_move_to(cr, reference[0].x, reference[0].y);
  for (const Point2& p : reference) cairo_line_to(cr, p.x, p.y);
  cairo_stroke(cr);
  cairo_set_dash(cr, nullptr, 0, 0);
}

// The footprint at each pose, faint, and the line through them.
void drawPath(cairo_t* cr, const std::vector<Pose2>& path, const Footprint& footprint,
              const double pixel) {
  cairo_set_source_rgba(cr, 0.85, 0.1, 0.1, 0.35);
  cairo_set_line_width(cr, 1 * pixel);
  for (const Pose2& p : path) footprintAt(cr, footprint, p);
  cairo_stroke(cr);
  cairo_set_source_rgb(cr, 0.85, 0.1, 0.1);
  cairo_set_line_width(cr, 3 * pixel);
  cairo_move_to(cr, path[0].x, path[0].y);
  for (const Pose2& p : path) cairo_line_to(cr, p.x, p.y);
  cairo_stroke(cr);
}

// A dot at the start, the goal region's circle.
void drawStartAndGoal(cairo_t* cr, const PictureContent& content, const double pixel) {
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  cairo_arc(cr, content.start.x, content.start.y, 0.3, 0, 2 * M_PI);
  cairo_fill(cr);
  cairo_set_source_rgb(cr, 0.1, 0.6, 0.2);
  cairo_set_line_width(cr, 2 * pixel);
  cairo_arc(cr, content.goal.x, content.goal.y, content.goal_tolerance, 0, 2 * M_PI);
  cairo_stroke(cr);
}

// The legend's lines, then the colours' keys, in pixels from (x, kBorder).
void drawLegend(cairo_t* cr, const std::vector<std::string>& legend, const double x) {
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, 14);
  double y = kBorder + 16;
  cairo_set_source_rgb(cr, 0, 0, 0);
  for (const std::string& line : legend) {
    cairo_move_to(cr, x, y);
    cairo_show_text(cr, line.c_str());
    y += 20;
  }
  const struct {
    double r, g, b;
    const char* text;
  } keys[] = {{0.85, 0.1, 0.1, "path (footprint at its poses)"},
              {0.1, 0.6, 0.2, "optimum reference, goal region"},
              {0.2, 0.4, 0.8, "tree"},
              {0.55, 0.42, 0.30, "blocks"}};
  y += 10;
  for (const auto& key : keys) {
    cairo_set_source_rgb(cr, key.r, key.g, key.b);
    cairo_rectangle(cr, x, y - 10, 18, 10);
    cairo_fill(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_move_to(cr, x + 26, y);
    cairo_show_text(cr, key.text);
    y += 20;
  }
}

}  // namespace

void drawPicture(const PictureContent& content, const std::string& file) {
  const World& world = *content.world;
  const double t = world.arena.wall_thickness;
  const double width_m = world.arena.size_x + 2 * t, height_m = world.arena.size_y + 2 * t;
  const double width = width_m * kPixelsPerMetre + 2 * kBorder + kLegend;
  const double height = height_m * kPixelsPerMetre + 2 * kBorder;

  const Surface surface = createSurface(file, width, height);
  const Context context(cairo_create(surface.get()));
  cairo_t* cr = context.get();
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);

  // World coordinates: metres, y up, the arena's centre in the middle.
  cairo_save(cr);
  cairo_translate(cr, kBorder + 0.5 * width_m * kPixelsPerMetre,
                  kBorder + 0.5 * height_m * kPixelsPerMetre);
  cairo_scale(cr, kPixelsPerMetre, -kPixelsPerMetre);
  cairo_translate(cr, -world.arena.center.x, -world.arena.center.y);
  const double pixel = 1.0 / kPixelsPerMetre;
  drawObstacles(cr, world);
  if (content.tree != nullptr) drawTree(cr, *content.tree, pixel);
  if (content.reference.size() >= 2) drawReference(cr, content.reference, pixel);
  if (!content.path.empty()) drawPath(cr, content.path, content.footprint, pixel);
  drawStartAndGoal(cr, content, pixel);
  cairo_restore(cr);

  drawLegend(cr, content.legend, width - kLegend + 10);
  writeSurface(surface.get(), file);
}

}  // namespace rrt_replanner::experiment
