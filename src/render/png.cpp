#include "hdrl/render/png.hpp"

#include <fmt/format.h>

#include "cairo_image.hpp"
#include "hdrl/error.hpp"

namespace hdrl {

void write_png(const Image& image, const std::filesystem::path& path) {
  const render_detail::CairoImage surface(image);
  const cairo_status_t status = cairo_surface_write_to_png(surface.get(), path.c_str());
  if (status != CAIRO_STATUS_SUCCESS) {
    throw Error(fmt::format("cannot write {}: {}", path.string(), cairo_status_to_string(status)));
  }
}

}  // namespace hdrl
