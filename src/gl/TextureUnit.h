#pragma once
/// A texture unit as a program's desc assigns it: the place of a sampler in
/// ProgramDesc::samplers. Textures and sampler objects are bound to these,
/// never to numbers written by hand.

#include "gl/Gl.h"

#include <string_view>

namespace pfx::gl {

struct ProgramDesc;

struct TextureUnit {
    TextureUnit() = default;
    explicit TextureUnit(GLuint unit) : index(unit) {}
    /// Adds sampler `name` to `desc` (throws if it is there already) and takes its unit.
    TextureUnit(ProgramDesc& desc, std::string_view name);
    GLuint index = 0;
};

} // namespace pfx::gl
