#pragma once
/// A shader that could not be loaded, compiled or linked. A RuntimeError
/// (exit code 1) for the command line; the viewer shows it and keeps the last
/// good program.

#include "core/Error.h"

namespace pfx::gl {

class ShaderError : public RuntimeError {
public:
    explicit ShaderError(const std::string& what) : RuntimeError(what) {}
};

} // namespace pfx::gl
