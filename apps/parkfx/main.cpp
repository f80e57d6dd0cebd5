// parkfx: the viewer (default) and the headless subcommands in one binary. This dispatcher
// is the one place that knows both front ends; they share only what apps/common holds.

#include "cli/Commands.h"
#include "common/CommandLine.h"
#include "common/System.h"
#include "core/Error.h"
#include "viewer/Viewer.h"

#include <iostream>

int main(int argc, char** argv) {
    using namespace pfx;
    const std::vector<std::string> args(argv + 1, argv + argc);
    const auto parsed = app::parse(args);
    if (const auto* exit = std::get_if<app::Exit>(&parsed)) {
        (exit->error ? std::cerr : std::cout) << exit->text << "\n";
        return exit->code;
    }
    const auto& o = std::get<app::Options>(parsed);
    app::startProcess(o.command == app::Command::View);
    try {
        switch (o.command) {
        case app::Command::Render:
            return cli::runRender(o);
        case app::Command::Gallery:
            return cli::runGallery(o);
        case app::Command::List:
            return cli::runList(o);
        case app::Command::Bench:
            return cli::runBench(o);
        case app::Command::Soak:
            return cli::runSoak(o);
        case app::Command::Record:
            return cli::runRecord(o);
        case app::Command::View:
            return viewer::run(o);
        }
    } catch (const UsageError& e) {
        std::cerr << "parkfx: " << e.what() << "\n";
        return kExitUsage;
    } catch (const RuntimeError& e) {
        std::cerr << "parkfx: " << e.what() << "\n";
        return kExitRuntime;
    } catch (const std::exception& e) {
        std::cerr << "parkfx: internal error: " << e.what() << "\n";
        return kExitRuntime;
    }
    return kExitRuntime;
}
