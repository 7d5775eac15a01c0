// hdrl render in a build that found no cairo or giflib when it was configured.

#include "hdrl/error.hpp"
#include "render_pictures.hpp"

namespace hdrl::cli {

void render_pictures(const RenderArgs& /*args*/) {
  throw Error(
      "this build of hdrl cannot draw pictures: install cairo and giflib (Debian: libcairo2-dev, "
      "libgif-dev; scripts/setup-debian.sh does) and reconfigure");
}

}  // namespace hdrl::cli
