#pragma once
/// Where shader text comes from, and how a shader file becomes the string
/// handed to the GL compiler.
///
/// Shader files carry no #version. expandShader() writes `#version 330 core`,
/// the variant #defines, then the file with every `#include "common/x.glsl"`
/// replaced by that file's text (each file at most once per shader), with
/// `#line` markers so that compiler messages can be mapped back to file:line.

#include "gl/Platform.h"

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace pfx::gl {

/// A read-only tree of shader files, addressed by paths like "common/frame.glsl".
class ShaderFiles {
public:
    virtual ~ShaderFiles() = default;
    virtual std::optional<std::string> read(const std::string& path) const = 0;
    /// Where the files come from, for messages ("embedded shaders", "directory X").
    virtual std::string describe() const = 0;
    /// Changes whenever any file changes (0 for sources that never change).
    virtual long long stamp() const { return 0; }
};

/// Files held in memory (the embedded copy built into the binary, or tests).
class MemoryShaderFiles : public ShaderFiles {
public:
    MemoryShaderFiles(std::map<std::string, std::string> files, std::string description);
    std::optional<std::string> read(const std::string& path) const override;
    std::string describe() const override { return m_description; }
    const std::map<std::string, std::string>& files() const { return m_files; }

private:
    std::map<std::string, std::string> m_files;
    std::string m_description;
};

/// Files read from a directory on every call (hot reload).
class DirectoryShaderFiles : public ShaderFiles {
public:
    /// Throws UsageError when `root` is not a readable directory.
    explicit DirectoryShaderFiles(std::filesystem::path root);
    std::optional<std::string> read(const std::string& path) const override;
    std::string describe() const override;
    long long stamp() const override;

private:
    std::filesystem::path m_root;
};

/// One shader stage's source, ready for glShaderSource.
struct ExpandedShader {
    std::string text;
    /// files[k] is the file that `#line N k` refers to.
    std::vector<std::string> files;
};

/// Throws ShaderError for a missing file or include.
/// The text starts with `target`'s header (gl/Platform.h), then the defines.
ExpandedShader expandShader(const ShaderFiles& files, const std::string& path,
                            const std::vector<std::string>& defines,
                            const ShaderTarget& target = {});

/// Rewrites compiler messages of the forms "0:12(3): ..." (Mesa) and
/// "0(12) : ..." (NVIDIA) to "common/lighting.glsl:12: ...".
std::string translateLog(const std::string& log, const std::vector<std::string>& files);

} // namespace pfx::gl
