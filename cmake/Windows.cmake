# The Windows cross-build (make windows, cmake/mingw-w64.cmake's toolchain): GLFW,
# libepoxy and GoogleTest as scripts/windows-deps installed them in
# PARKFX_WINDOWS_DEPS/prefix, the rest compiled from its sources (cmake/SourceDeps.cmake).
# GL is Windows' opengl32 through libepoxy (WGL).

set(PARKFX_DEPS_DIR "${PARKFX_WINDOWS_DEPS}")
include(cmake/SourceDeps.cmake)
find_package(Threads REQUIRED)
find_package(glfw3 REQUIRED CONFIG)

set(PARKFX_WINDOWS_PREFIX "${PARKFX_WINDOWS_DEPS}/prefix")
if(NOT EXISTS "${PARKFX_WINDOWS_PREFIX}/lib/libepoxy.a")
    message(FATAL_ERROR "the Windows build needs scripts/windows-deps first (make windows "
                        "runs it): no libepoxy in ${PARKFX_WINDOWS_PREFIX}")
endif()
add_library(PkgConfig::EPOXY STATIC IMPORTED)
set_target_properties(PkgConfig::EPOXY PROPERTIES
    IMPORTED_LOCATION "${PARKFX_WINDOWS_PREFIX}/lib/libepoxy.a"
    INTERFACE_INCLUDE_DIRECTORIES "${PARKFX_WINDOWS_PREFIX}/include"
    INTERFACE_LINK_LIBRARIES "opengl32;gdi32")

# The viewer's ImGui backends load GL through libepoxy, as on Linux.
add_library(parkfx_imgui_backends INTERFACE)
target_link_libraries(parkfx_imgui_backends INTERFACE parkfx_source_imgui)
target_compile_definitions(parkfx_source_imgui PUBLIC IMGUI_IMPL_OPENGL_LOADER_CUSTOM)
target_compile_options(parkfx_source_imgui PRIVATE -include epoxy/gl.h)
target_link_libraries(parkfx_source_imgui PUBLIC PkgConfig::EPOXY glfw)

# Paths, the command line and the console are UTF-8: every executable carries the manifest
# that makes UTF-8 its active code page (apps/parkfx/parkfx.rc).
add_compile_definitions(UNICODE _UNICODE WIN32_LEAN_AND_MEAN NOMINMAX)
set(PARKFX_RESOURCES "${PROJECT_SOURCE_DIR}/apps/parkfx/parkfx.rc")
