// parkfx: the viewer (default) and the headless subcommands in one binary.

#include "cli/CliOptions.h"
#include "cli/Commands.h"
#include "core/Error.h"
#include "viewer/Viewer.h"

#include <iostream>

int main(int argc, char** argv) {
    using namespace pfx;
    const std::vector<std::string> args(argv + 1, argv + argc);
    const auto parsed = cli::parse(args);
    if (const auto* exit = std::get_if<cli::Exit>(&parsed)) {
        (exit->error ? std::cerr : std::cout) << exit->text << "\n";
        return exit->code;
    }
    const auto& o = std::get<cli::Options>(parsed);
    try {
        switch (o.command) {
        case cli::Command::Render: return cli::runRender(o);
        case cli::Command::Gallery: return cli::runGallery(o);
        case cli::Command::List: return cli::runList(o);
        case cli::Command::Bench: return cli::runBench(o);
        case cli::Command::Soak: return cli::runSoak(o);
        case cli::Command::View: return viewer::run(o);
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
