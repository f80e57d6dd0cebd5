# The command line (headless subcommands) and the viewer, linked into one
# binary: parkfx.

add_library(parkfx_cli STATIC cli/CliOptions.cpp cli/Commands.cpp cli/Bench.cpp cli/Soak.cpp)
parkfx_precompile(parkfx_cli)
target_include_directories(parkfx_cli PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(parkfx_cli PUBLIC parkfx_engine CLI11::CLI11 PRIVATE parkfx_warnings)

if(PARKFX_BUILD_VIEWER)
    set(IMGUI_BACKENDS /usr/share/doc/libimgui-dev/examples/backends)
    add_library(parkfx_imgui_backends STATIC
        ${IMGUI_BACKENDS}/imgui_impl_glfw.cpp ${IMGUI_BACKENDS}/imgui_impl_opengl3.cpp)
    target_include_directories(parkfx_imgui_backends PUBLIC /usr/include/imgui/backends)
    target_compile_definitions(parkfx_imgui_backends PUBLIC IMGUI_IMPL_OPENGL_LOADER_CUSTOM)
    target_compile_options(parkfx_imgui_backends PRIVATE -include epoxy/gl.h)
    target_link_libraries(parkfx_imgui_backends PUBLIC PkgConfig::IMGUI PkgConfig::EPOXY glfw)

    add_library(parkfx_viewer STATIC viewer/Viewer.cpp viewer/Panels.cpp viewer/Window.cpp)
    target_link_libraries(parkfx_viewer PUBLIC parkfx_cli parkfx_imgui_backends
                          PRIVATE parkfx_warnings)
else()
    add_library(parkfx_viewer STATIC viewer/NoViewer.cpp)
    target_link_libraries(parkfx_viewer PUBLIC parkfx_cli PRIVATE parkfx_warnings)
endif()
target_include_directories(parkfx_viewer PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")

add_executable(parkfx cli/main.cpp)
target_link_libraries(parkfx PRIVATE parkfx_cli parkfx_viewer parkfx_warnings)
# The binary sits at the top of the build directory, where the README says.
set_target_properties(parkfx PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}")
