#pragma once
/// The headless subcommands of parkfx. Each returns the process exit code
/// and throws UsageError (exit 2) or RuntimeError (exit 1) for main() to report.

#include "common/CommandLine.h"

namespace pfx::gl {
class Context;
}

namespace pfx::cli {

int runRender(const app::Options& o);
int runGallery(const app::Options& o);
int runList(const app::Options& o);
int runBench(const app::Options& o);
int runSoak(const app::Options& o);
int runRecord(const app::Options& o);

/// Refuses Mesa's no-op driver (UsageError): it would write blank images.
void requireDrawingDriver(const gl::Context& ctx);

} // namespace pfx::cli
