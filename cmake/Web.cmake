# The browser build (emscripten, WebGL2): the dependencies scripts/web-deps put in
# PARKFX_WEB_DEPS (cmake/SourceDeps.cmake); GL and GLFW are emscripten's.

set(PARKFX_WEB_DEPS "${PROJECT_SOURCE_DIR}/build/web-deps" CACHE PATH
    "what scripts/web-deps fetched (headers, Debian source packages)")
set(PARKFX_DEPS_DIR "${PARKFX_WEB_DEPS}")

# Emscripten: C++ exceptions (parkfx reports bad input with them) and its GLFW.
add_compile_options(-fexceptions)
add_compile_definitions(GLFW_INCLUDE_NONE) # the GL header is gl/Gl.h's
add_link_options(-fexceptions -sUSE_GLFW=3)

include(cmake/SourceDeps.cmake)
add_library(Threads::Threads INTERFACE IMPORTED)
add_library(PkgConfig::EPOXY INTERFACE IMPORTED) # the GL is emscripten's WebGL2
