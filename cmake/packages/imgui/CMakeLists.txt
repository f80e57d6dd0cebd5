# Dear ImGui installed as a package manager installs it, so that the Windows cross-build
# finds it through find_package as a build on Windows does (cmake/Dependencies.cmake):
# the layout of vcpkg's imgui[glfw-binding,opengl3-binding]: one library with imgui_stdlib
# and the GLFW and OpenGL 3 backends (the latter with ImGui's own GL loader), every header
# in include/, the CMake package "imgui" with the target imgui::imgui.
# scripts/windows-deps builds Debian's ImGui sources with it (IMGUI_SOURCE_DIR).
cmake_minimum_required(VERSION 3.25)
project(imgui LANGUAGES CXX)

if(NOT EXISTS "${IMGUI_SOURCE_DIR}/imgui.h")
    message(FATAL_ERROR "IMGUI_SOURCE_DIR must name a Dear ImGui source folder, "
                        "not '${IMGUI_SOURCE_DIR}'")
endif()
find_package(glfw3 CONFIG REQUIRED)

set(src "${IMGUI_SOURCE_DIR}")
add_library(imgui STATIC
    "${src}/imgui.cpp" "${src}/imgui_draw.cpp" "${src}/imgui_tables.cpp"
    "${src}/imgui_widgets.cpp" "${src}/imgui_demo.cpp" "${src}/misc/cpp/imgui_stdlib.cpp"
    "${src}/backends/imgui_impl_glfw.cpp" "${src}/backends/imgui_impl_opengl3.cpp")
target_include_directories(imgui PUBLIC
    "$<BUILD_INTERFACE:${src};${src}/backends;${src}/misc/cpp>" "$<INSTALL_INTERFACE:include>")
target_link_libraries(imgui PUBLIC glfw)
if(WIN32)
    target_link_libraries(imgui PUBLIC opengl32)
endif()

install(TARGETS imgui EXPORT imgui-targets ARCHIVE DESTINATION lib)
install(FILES "${src}/imgui.h" "${src}/imconfig.h" "${src}/imgui_internal.h"
    "${src}/imstb_rectpack.h" "${src}/imstb_textedit.h" "${src}/imstb_truetype.h"
    "${src}/misc/cpp/imgui_stdlib.h" "${src}/backends/imgui_impl_glfw.h"
    "${src}/backends/imgui_impl_opengl3.h" "${src}/backends/imgui_impl_opengl3_loader.h"
    DESTINATION include)
install(EXPORT imgui-targets NAMESPACE imgui:: DESTINATION share/imgui)
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/imgui-config.cmake"
     "include(CMakeFindDependencyMacro)\n"
     "find_dependency(glfw3 CONFIG)\n"
     "include(\"\${CMAKE_CURRENT_LIST_DIR}/imgui-targets.cmake\")\n")
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/imgui-config.cmake" DESTINATION share/imgui)
