#include "picture_surface.h"

#include <cairo-svg.h>

#include <stdexcept>

namespace rrt_replanner::experiment {
namespace {

PictureFormat formatOf(const std::string& file) {
  const std::optional<PictureFormat> format = pictureFormat(file);
  if (!format) {
    throw std::runtime_error("picture '" + file + "': the name must end in .png or .svg");
  }
  return *format;
}

}  // namespace

std::optional<PictureFormat> pictureFormat(const std::string& file) {
  const auto ends = [&file](const std::string& suffix) {
    return file.size() > suffix.size() &&
           file.compare(file.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  if (ends(".png")) return PictureFormat::kPng;
  if (ends(".svg")) return PictureFormat::kSvg;
  return std::nullopt;
}

Surface createSurface(const std::string& file, const double width, const double height) {
  Surface surface(formatOf(file) == PictureFormat::kSvg
                      ? cairo_svg_surface_create(file.c_str(), width, height)
                      : cairo_image_surface_create(CAIRO_FORMAT_ARGB32, static_cast<int>(width),
                                                   static_cast<int>(height)));
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error("picture '" + file + "': cannot create it");
  }
  return surface;
}

void writeSurface(cairo_surface_t* surface, const std::string& file) {
  if (formatOf(file) == PictureFormat::kSvg) {
    cairo_surface_finish(surface);
  } else if (cairo_surface_write_to_png(surface, file.c_str()) != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error("picture '" + file + "': cannot write it");
  }
  if (cairo_surface_status(surface) != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error("picture '" + file + "': cannot write it");
  }
}

}  // namespace rrt_replanner::experiment
