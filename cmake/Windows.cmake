# Windows (make windows's cross-build, or a build on Windows with MinGW-w64): what differs
# from Linux in the build itself. The libraries come as on Linux (cmake/Dependencies.cmake);
# the code that differs lives behind the platform seam (docs/architecture.md).

if(MSVC)
    message(FATAL_ERROR "parkfx builds with GCC or Clang; on Windows that is MinGW-w64 "
                        "(the README's Windows section: MSYS2's MINGW64 GCC with vcpkg's "
                        "x64-mingw-static libraries). MSVC is not supported.")
endif()

# Paths, the command line and the console are UTF-8: every executable carries the manifest
# that makes UTF-8 its active code page (apps/parkfx/parkfx.rc).
add_compile_definitions(UNICODE _UNICODE WIN32_LEAN_AND_MEAN NOMINMAX)
set(PARKFX_RESOURCES "${PROJECT_SOURCE_DIR}/apps/parkfx/parkfx.rc")
