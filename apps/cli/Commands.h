#pragma once
/// The headless subcommands of parkfx. Each returns the process exit code
/// and throws UsageError (exit 2) or RuntimeError (exit 1) for main() to report.

#include "common/CommandLine.h"

namespace pfx::cli {

int runRender(const app::Options& o);
int runGallery(const app::Options& o);
int runList(const app::Options& o);
int runBench(const app::Options& o);
int runSoak(const app::Options& o);

} // namespace pfx::cli
