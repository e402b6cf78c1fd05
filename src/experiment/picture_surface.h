// The cairo surface a picture is drawn on, PNG or SVG by the file's extension, and its writing:
// what the world pictures (picture.h) and the anytime plot (anytime_plot.h) share.
#pragma once

#include <cairo.h>

#include <memory>
#include <optional>
#include <string>

namespace rrt_replanner::experiment {

enum class PictureFormat { kPng, kSvg };

// The format a file name asks for by its extension (".png", ".svg", after a name), if either.
std::optional<PictureFormat> pictureFormat(const std::string& file);

struct SurfaceDeleter {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct ContextDeleter {
  void operator()(cairo_t* c) const { cairo_destroy(c); }
};
using Surface = std::unique_ptr<cairo_surface_t, SurfaceDeleter>;
using Context = std::unique_ptr<cairo_t, ContextDeleter>;

// An SVG surface writing to `file`, or an image to write as PNG when drawn. Throws
// std::runtime_error naming the file if it has another extension or cannot be created.
Surface createSurface(const std::string& file, double width, double height);

// Writes a surface made by createSurface(file, ...) to `file` (throws as createSurface).
void writeSurface(cairo_surface_t* surface, const std::string& file);

}  // namespace rrt_replanner::experiment
