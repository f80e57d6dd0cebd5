# The libraries parkfx links, on Linux and on Windows (not the browser: cmake/Web.cmake).
# Each is found as a package manager installs it, through its CMake package (Debian's
# packages, vcpkg, the Windows cross-build's prefix of scripts/windows-deps), and where
# Debian has none, the Debian way. What src/ and apps/ link:
#   PkgConfig::EPOXY        libepoxy (its pkg-config file: Debian, vcpkg, MSYS2 all have it)
#   glm::glm  CLI11::CLI11  nlohmann_json::nlohmann_json  tinyobjloader::tinyobjloader
#   meshoptimizer::meshoptimizer  glfw  Threads::Threads   their own CMake packages
#   parkfx_stb              stb_image and stb_image_write: Debian's libstb (pkg-config), or
#                           the headers alone (vcpkg: include/, MSYS2: include/stb/) with
#                           their implementations compiled here
#   parkfx_imgui_backends   Dear ImGui with its GLFW and OpenGL 3 backends: the CMake package
#                           imgui (vcpkg's imgui[glfw-binding,opengl3-binding], backends in
#                           its library), or Debian's libimgui with the backends' sources
#                           of its documentation, built here on libepoxy

find_package(PkgConfig REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
if(WIN32) # a static libepoxy's own dependencies (its .pc file may list them as private)
    target_link_libraries(PkgConfig::EPOXY INTERFACE opengl32 gdi32)
endif()
find_package(Threads REQUIRED)
find_package(glm CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(tinyobjloader CONFIG REQUIRED)
find_package(meshoptimizer CONFIG REQUIRED)

add_library(parkfx_stb INTERFACE)
pkg_check_modules(STB QUIET IMPORTED_TARGET stb)
if(STB_FOUND)
    target_link_libraries(parkfx_stb INTERFACE PkgConfig::STB)
else()
    find_path(PARKFX_STB_INCLUDE_DIR stb_image_write.h PATH_SUFFIXES stb)
    if(NOT PARKFX_STB_INCLUDE_DIR)
        message(FATAL_ERROR "stb (stb_image.h, stb_image_write.h) was not found: install "
                            "libstb-dev (Debian) or the package manager's stb")
    endif()
    add_library(parkfx_stb_implementation STATIC "${CMAKE_CURRENT_LIST_DIR}/StbImplementation.cpp")
    target_include_directories(parkfx_stb_implementation SYSTEM PUBLIC "${PARKFX_STB_INCLUDE_DIR}")
    target_link_libraries(parkfx_stb INTERFACE parkfx_stb_implementation)
endif()

if(PARKFX_BUILD_VIEWER OR WIN32) # Windows' headless context is a hidden GLFW window
    find_package(glfw3 CONFIG REQUIRED)
endif()
if(PARKFX_BUILD_VIEWER)
    add_library(parkfx_imgui_backends INTERFACE)
    find_package(imgui CONFIG QUIET)
    if(imgui_FOUND)
        get_target_property(PARKFX_IMGUI_INCLUDES imgui::imgui INTERFACE_INCLUDE_DIRECTORIES)
        find_path(PARKFX_IMGUI_BACKEND_DIR imgui_impl_opengl3.h PATHS ${PARKFX_IMGUI_INCLUDES}
                  NO_DEFAULT_PATH NO_CMAKE_FIND_ROOT_PATH)
        if(NOT PARKFX_IMGUI_BACKEND_DIR OR NOT EXISTS "${PARKFX_IMGUI_BACKEND_DIR}/imgui_impl_glfw.h")
            message(FATAL_ERROR "Dear ImGui was found (${imgui_DIR}) without its GLFW and "
                "OpenGL 3 backends, which the viewer needs: with vcpkg, install "
                "imgui[glfw-binding,opengl3-binding] (vcpkg.json asks for them)")
        endif()
        target_link_libraries(parkfx_imgui_backends INTERFACE imgui::imgui glfw)
    else()
        pkg_check_modules(IMGUI IMPORTED_TARGET imgui)
        find_path(PARKFX_IMGUI_BACKEND_SOURCES imgui_impl_glfw.cpp
                  PATHS /usr/share/doc/libimgui-dev/examples/backends NO_DEFAULT_PATH)
        if(NOT IMGUI_FOUND OR NOT PARKFX_IMGUI_BACKEND_SOURCES)
            message(FATAL_ERROR "Dear ImGui was not found, neither its CMake package (imgui, "
                "with the GLFW and OpenGL 3 backends) nor Debian's libimgui-dev")
        endif()
        add_library(parkfx_imgui_debian_backends STATIC
            "${PARKFX_IMGUI_BACKEND_SOURCES}/imgui_impl_glfw.cpp"
            "${PARKFX_IMGUI_BACKEND_SOURCES}/imgui_impl_opengl3.cpp")
        target_include_directories(parkfx_imgui_debian_backends PUBLIC /usr/include/imgui/backends)
        target_compile_definitions(parkfx_imgui_debian_backends PUBLIC
                                   IMGUI_IMPL_OPENGL_LOADER_CUSTOM)
        target_compile_options(parkfx_imgui_debian_backends PRIVATE -include epoxy/gl.h)
        target_link_libraries(parkfx_imgui_debian_backends PUBLIC PkgConfig::IMGUI
                              PkgConfig::EPOXY glfw)
        target_link_libraries(parkfx_imgui_backends INTERFACE parkfx_imgui_debian_backends)
    endif()
endif()
