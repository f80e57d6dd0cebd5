// The viewer's entry point in a build without it (-DPARKFX_BUILD_VIEWER=OFF):
// a clear message instead of a missing symbol.

#include "core/Error.h"
#include "viewer/Viewer.h"

namespace pfx::viewer {

int run(const app::Options& /*o*/) {
    throw RuntimeError("this parkfx was built without the viewer (PARKFX_BUILD_VIEWER=OFF): "
                       "use 'parkfx render' or 'parkfx gallery'");
}

} // namespace pfx::viewer
