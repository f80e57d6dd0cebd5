// parkfx_shader_lint VALIDATOR [--self-test]: compiles every program variant of the renderer
// and of every registered technique with glslangValidator, offline and without GL, as GLSL
// 3.30 core and as GLSL ES 3.00 (the platform seam's two targets, gl/Platform.h; ES without
// the clip-distance extension, its lowest form). glslang enforces both strictly, so this
// catches shaders that only a lenient driver accepts.
// --self-test lints deliberately broken copies of the shaders and succeeds only if the
// breakage is reported as failing, with the right file:line (so the lint itself can fail).

#include "../support/Process.h"
#include "gl/ShaderSource.h"
#include "render/Effect.h"
#include "render/Embedded.h"
#include "render/LimitReference.h"
#include "render/Renderer.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

/// Runs `validator --stdin -S stage` with `text` on stdin.
pfx::test::ProcessResult runValidator(const std::string& validator, const std::string& stage,
                                      const std::string& text) {
    return pfx::test::runProcess({validator, "--stdin", "-S", stage}, text);
}

/// glslang's "ERROR: 3:12: ..." lines as file:line (translateLog); the "stdin" banner and
/// blank lines are dropped.
std::string readableLog(const std::string& output, const std::vector<std::string>& files) {
    std::istringstream in(output);
    std::string line;
    std::string reshaped;
    while (std::getline(in, line)) {
        while (!line.empty() && (line.back() == ' ' || line.back() == '\r')) {
            line.pop_back();
        }
        if (line.empty() || line == "stdin") {
            continue;
        }
        reshaped += line + "\n";
    }
    return pfx::gl::translateLog(reshaped, files);
}

struct StageReport {
    std::string label; ///< "phong [SHADOW_VSM] frag scene/phong.frag"
    bool ok = false;
    std::string log; ///< file:line messages when not ok
};

/// The shader targets every program is linted for.
const std::vector<std::pair<std::string, pfx::gl::ShaderTarget>>& targets() {
    static const std::vector<std::pair<std::string, pfx::gl::ShaderTarget>> all = {
        {"330", {pfx::gl::ShaderDialect::Glsl330Core, true}},
        {"es300", {pfx::gl::ShaderDialect::GlslEs300, false}}};
    return all;
}

std::vector<StageReport> lintProgram(const std::string& validator,
                                     const pfx::gl::ShaderFiles& files,
                                     const pfx::gl::ProgramDesc& desc,
                                     const std::string& targetName,
                                     const pfx::gl::ShaderTarget& target) {
    std::vector<StageReport> reports;
    std::string defines;
    for (const std::string& d : desc.defines) {
        defines += (defines.empty() ? "" : ", ") + d;
    }
    const std::string name = desc.name + (defines.empty() ? "" : " [" + defines + "]");
    // A compute program: its one stage, as desktop GLSL 4.30 (ES 3.00 has no compute).
    const bool compute = !desc.compute.empty();
    if (compute && target.dialect != pfx::gl::ShaderDialect::Glsl330Core) {
        return reports;
    }
    pfx::gl::ShaderTarget stageTarget = target;
    stageTarget.compute = compute;
    const std::vector<std::pair<std::string, std::string>> stages =
        compute ? std::vector<std::pair<std::string, std::string>>{{"comp", desc.compute}}
                : std::vector<std::pair<std::string, std::string>>{{"vert", desc.vertex},
                                                                   {"frag", desc.fragment}};
    for (const auto& [stage, path] : stages) {
        StageReport r;
        r.label = targetName + " " + name + " " + stage + " " + path;
        try {
            const pfx::gl::ExpandedShader shader =
                pfx::gl::expandShader(files, path, desc.defines, stageTarget);
            const pfx::test::ProcessResult v = runValidator(validator, stage, shader.text);
            r.ok = v.exitCode == 0;
            if (!r.ok) {
                r.log = readableLog(v.output, shader.files);
                if (r.log.empty()) {
                    r.log = "glslangValidator exited with " + std::to_string(v.exitCode);
                }
            }
        } catch (const std::exception& e) {
            r.log = e.what();
        }
        reports.push_back(std::move(r));
    }
    return reports;
}

/// Every define the registered techniques' shading options add to a lit program.
std::vector<std::string> shadingDefines() {
    std::vector<std::string> defines;
    for (const pfx::EffectInfo& e : pfx::effectRegistry()) {
        for (const pfx::ShadingOption& option : e.shading) {
            defines.push_back(option.define);
        }
    }
    return defines;
}

/// Every program variant: the base renderer's, the benchmark's limit reference's and
/// every registered technique's, once each; a shaded one (drawn in the lit scene) with
/// every combination of the shading defines, in their registry order as the renderer
/// appends them.
std::vector<pfx::gl::ProgramDesc> allVariants() {
    std::vector<pfx::gl::ProgramDesc> all = pfx::Renderer::programs();
    for (pfx::gl::ProgramDesc& d : pfx::LimitReference::programs()) {
        all.push_back(std::move(d));
    }
    for (const pfx::EffectInfo& e : pfx::effectRegistry()) {
        for (pfx::gl::ProgramDesc& d : e.programs()) {
            all.push_back(std::move(d));
        }
    }
    const std::vector<std::string> defines = shadingDefines();
    std::set<std::string> seen;
    std::vector<pfx::gl::ProgramDesc> unique;
    for (const pfx::gl::ProgramDesc& base : all) {
        const std::size_t combinations = base.shaded ? std::size_t{1} << defines.size() : 1;
        for (std::size_t mask = 0; mask < combinations; ++mask) {
            pfx::gl::ProgramDesc d = base;
            for (std::size_t i = 0; i < defines.size(); ++i) {
                if ((mask >> i & 1u) != 0) {
                    d.defines.push_back(defines[i]);
                }
            }
            if (seen.insert(d.key()).second) {
                unique.push_back(std::move(d));
            }
        }
    }
    return unique;
}

/// Lints `programs`, printing one line per stage; returns the number of failing stages.
int lintAll(const std::string& validator, const pfx::gl::ShaderFiles& files,
            const std::vector<pfx::gl::ProgramDesc>& programs, const std::string& indent = "",
            int* stages = nullptr) {
    int failures = 0;
    for (const auto& [targetName, target] : targets()) {
        for (const pfx::gl::ProgramDesc& desc : programs) {
            for (const StageReport& r : lintProgram(validator, files, desc, targetName, target)) {
                if (stages != nullptr) {
                    ++*stages;
                }
                if (r.ok) {
                    std::cout << indent << "ok    " << r.label << "\n";
                    continue;
                }
                ++failures;
                std::cout << indent << "FAIL  " << r.label << "\n";
                std::istringstream log(r.log);
                for (std::string line; std::getline(log, line);) {
                    std::cout << indent << "      " << line << "\n";
                }
            }
        }
    }
    return failures;
}

int lineCount(const std::string& text) {
    int n = 0;
    for (const char c : text) {
        n += c == '\n' ? 1 : 0;
    }
    return n + (text.empty() || text.back() == '\n' ? 0 : 1);
}

/// A copy of the shaders with `broken` given one bad line at its end; returns that line's
/// "file:line" through `where`.
pfx::gl::MemoryShaderFiles breakFile(const std::string& broken, const std::string& badLine,
                                     std::string& where) {
    std::map<std::string, std::string> files = pfx::embeddedShaders();
    std::string& text = files.at(broken);
    if (!text.empty() && text.back() != '\n') {
        text += '\n';
    }
    where = broken + ":" + std::to_string(lineCount(text) + 1) + ":";
    text += badLine + "\n";
    return pfx::gl::MemoryShaderFiles(std::move(files), "self-test copy breaking " + broken);
}

/// The first #include of `path`, or "" if it has none.
std::string firstInclude(const std::string& path) {
    static const std::regex kInclude(R"(^\s*#\s*include\s+\"([^\"]+)\"\s*$)");
    std::istringstream in(pfx::embeddedShaders().at(path));
    for (std::string line; std::getline(in, line);) {
        std::smatch m;
        if (std::regex_match(line, m, kInclude)) {
            return m[1].str();
        }
    }
    return "";
}

/// Lints the first program untouched (must pass), then with a bad line in its fragment file
/// and in a file its vertex stage includes (each must fail, naming that file and line).
int selfTest(const std::string& validator) {
    const std::vector<pfx::gl::ProgramDesc> programs = allVariants();
    if (programs.empty()) {
        std::cout << "self-test: no programs to lint\n";
        return 1;
    }
    const pfx::gl::ProgramDesc& desc = programs.front();
    bool good = true;

    std::cout << "self-test: the untouched program must pass\n";
    const pfx::gl::MemoryShaderFiles intact(pfx::embeddedShaders(), "the built-in shaders");
    if (lintAll(validator, intact, {desc}, "  ") != 0) {
        std::cout << "self-test: FAILED: the untouched program '" << desc.name
                  << "' does not pass, so the broken cases would prove nothing\n";
        good = false;
    }

    std::vector<std::pair<std::string, std::string>> cases = {
        {desc.fragment, "float parkfxSelfTest = parkfxUndeclaredIdentifier;"}};
    const std::string include = firstInclude(desc.vertex);
    cases.emplace_back(include.empty() ? desc.vertex : include, "#error parkfx self-test");
    for (const auto& [file, badLine] : cases) {
        std::string where;
        const pfx::gl::MemoryShaderFiles broken = breakFile(file, badLine, where);
        std::cout << "self-test: '" << badLine << "' appended to " << file << " must fail at "
                  << where << "\n";
        std::ostringstream captured;
        std::streambuf* old = std::cout.rdbuf(captured.rdbuf());
        const int failures = lintAll(validator, broken, {desc}, "  ");
        std::cout.rdbuf(old);
        std::cout << captured.str();
        if (failures == 0) {
            std::cout << "self-test: FAILED: the broken program was reported as passing\n";
            good = false;
        } else if (captured.str().find(where) == std::string::npos) {
            std::cout << "self-test: FAILED: the failure does not name " << where << "\n";
            good = false;
        }
    }
    std::cout << (good ? "self-test: ok, broken shaders are reported as failing\n"
                       : "self-test: FAILED\n");
    return good ? 0 : 1;
}

} // namespace

int main(int argc, char** argv) {
    if (argc < 2 || argc > 3 || (argc == 3 && std::string(argv[2]) != "--self-test")) {
        std::cerr << "usage: parkfx_shader_lint GLSLANG_VALIDATOR [--self-test]\n";
        return 1;
    }
    const std::string validator = argv[1];
    struct stat st {};
    if (stat(validator.c_str(), &st) != 0 || !S_ISREG(st.st_mode) ||
        access(validator.c_str(), X_OK) != 0) {
        std::cerr << "parkfx_shader_lint: glslangValidator '" << validator
                  << "' is missing or not an executable file\n";
        return 1;
    }
    if (argc == 3) {
        return selfTest(validator);
    }
    const std::vector<pfx::gl::ProgramDesc> programs = allVariants();
    const pfx::gl::MemoryShaderFiles files(pfx::embeddedShaders(), "the built-in shaders");
    int stages = 0;
    const int failures = lintAll(validator, files, programs, "", &stages);
    std::cout << programs.size() << " programs, " << stages << " stages in " << targets().size()
              << " shading languages, " << failures << " failing\n";
    return failures == 0 ? 0 : 1;
}
