#include "gl/ShaderSource.h"

#include "core/Error.h"
#include "core/Paths.h"
#include "gl/ShaderError.h"

#include <algorithm>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

namespace pfx::gl {

MemoryShaderFiles::MemoryShaderFiles(std::map<std::string, std::string> files,
                                     std::string description)
    : m_files(std::move(files)), m_description(std::move(description)) {}

std::optional<std::string> MemoryShaderFiles::read(const std::string& path) const {
    const auto it = m_files.find(path);
    if (it == m_files.end()) {
        return std::nullopt;
    }
    return it->second;
}

DirectoryShaderFiles::DirectoryShaderFiles(std::filesystem::path root) : m_root(std::move(root)) {
    std::error_code ec;
    if (!std::filesystem::is_directory(m_root, ec)) {
        throw UsageError("shader directory '" + utf8(m_root) +
                         "' does not exist or is not a directory");
    }
}

std::optional<std::string> DirectoryShaderFiles::read(const std::string& path) const {
    std::ifstream in(m_root / path, std::ios::binary);
    if (!in) {
        return std::nullopt;
    }
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

std::string DirectoryShaderFiles::describe() const {
    return "directory " + utf8(m_root);
}

long long DirectoryShaderFiles::stamp() const {
    long long newest = 0;
    long long count = 0;
    std::error_code ec;
    for (auto it = std::filesystem::recursive_directory_iterator(m_root, ec);
         !ec && it != std::filesystem::recursive_directory_iterator(); it.increment(ec)) {
        std::error_code fileEc;
        const auto t = std::filesystem::last_write_time(it->path(), fileEc);
        if (!fileEc) {
            newest = std::max(newest, static_cast<long long>(t.time_since_epoch().count()));
        }
        ++count;
    }
    // Deleting a file changes the count even when no time grows.
    return newest ^ (count << 1);
}

namespace {

struct Expander {
    const ShaderFiles& files;
    ExpandedShader out;
    std::set<std::string> included;

    int fileIndex(const std::string& path) {
        out.files.push_back(path);
        return static_cast<int>(out.files.size()) - 1;
    }

    void expand(const std::string& path, const std::string& includedFrom, int fromLine, int depth) {
        if (depth > 16) {
            throw ShaderError("#include nesting deeper than 16 at " + includedFrom + ":" +
                              std::to_string(fromLine) + " (an include cycle?)");
        }
        if (included.contains(path)) {
            return; // every file at most once per shader
        }
        included.insert(path);
        const std::optional<std::string> text = files.read(path);
        if (!text) {
            if (includedFrom.empty()) {
                throw ShaderError("shader file '" + path + "' not found in " + files.describe());
            }
            throw ShaderError(includedFrom + ":" + std::to_string(fromLine) + ": #include \"" +
                              path + "\" not found in " + files.describe());
        }
        const int index = fileIndex(path);
        out.text += "#line 1 " + std::to_string(index) + "\n";
        std::istringstream lines(*text);
        std::string line;
        int number = 0;
        static const std::regex kInclude(R"(^\s*#\s*include\s+\"([^\"]+)\"\s*(//.*)?$)");
        static const std::regex kVersion(R"(^\s*#\s*version\b.*)");
        static const std::regex kIf(R"(^\s*#\s*(if|ifdef|ifndef)\b.*)");
        static const std::regex kEndif(R"(^\s*#\s*endif\b.*)");
        int conditionals = 0;
        while (std::getline(lines, line)) {
            ++number;
            if (!line.empty() && line.back() == '\r') {
                line.pop_back();
            }
            std::smatch m;
            if (std::regex_match(line, kIf)) {
                ++conditionals;
            } else if (std::regex_match(line, kEndif)) {
                --conditionals;
            }
            if (std::regex_match(line, m, kInclude)) {
                if (conditionals > 0) {
                    // A skipped block would also skip the #line markers round the
                    // included text, and every later line number would be wrong.
                    throw ShaderError(path + ":" + std::to_string(number) +
                                      ": #include inside #if/#ifdef: include unconditionally "
                                      "and put the condition inside the included file");
                }
                expand(m[1].str(), path, number, depth + 1);
                out.text +=
                    "#line " + std::to_string(number + 1) + " " + std::to_string(index) + "\n";
            } else if (std::regex_match(line, kVersion)) {
                throw ShaderError(path + ":" + std::to_string(number) +
                                  ": shader files carry no #version (the loader adds it)");
            } else {
                out.text += line;
                out.text += '\n';
            }
        }
    }
};

} // namespace

ExpandedShader expandShader(const ShaderFiles& files, const std::string& path,
                            const std::vector<std::string>& defines, const ShaderTarget& target) {
    Expander e{files, {}, {}};
    e.out.text = shaderHeader(target);
    for (const std::string& d : defines) {
        e.out.text += "#define " + d + "\n";
    }
    e.expand(path, "", 0, 0);
    return std::move(e.out);
}

std::string translateLog(const std::string& log, const std::vector<std::string>& files) {
    // Mesa: "0:12(3): error: ..."; NVIDIA: "0(12) : error C1008: ...";
    // glslang (the lint): "ERROR: 0:12: 'x' : undeclared identifier".
    static const std::regex kMesa(R"(^(\d+):(\d+)\((\d+)\):\s*(.*)$)");
    static const std::regex kNvidia(R"(^(\d+)\((\d+)\)\s*:\s*(.*)$)");
    static const std::regex kGlslang(R"(^(ERROR|WARNING): (\d+):(\d+): (.*)$)");
    std::istringstream in(log);
    std::string line;
    std::string out;
    const auto name = [&](const std::string& index) {
        const auto k = static_cast<std::size_t>(std::stoul(index));
        return k < files.size() ? files[k] : "string " + index;
    };
    while (std::getline(in, line)) {
        std::smatch m;
        if (std::regex_match(line, m, kMesa)) {
            out += name(m[1].str()) + ":" + m[2].str() + ":" + m[3].str() + ": " + m[4].str();
        } else if (std::regex_match(line, m, kNvidia)) {
            out += name(m[1].str()) + ":" + m[2].str() + ": " + m[3].str();
        } else if (std::regex_match(line, m, kGlslang)) {
            std::string level = m[1].str();
            std::transform(level.begin(), level.end(), level.begin(),
                           [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
            out += name(m[2].str()) + ":" + m[3].str() + ": " + level + ": " + m[4].str();
        } else {
            out += line;
        }
        out += '\n';
    }
    while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) {
        out.pop_back();
    }
    return out;
}

} // namespace pfx::gl
