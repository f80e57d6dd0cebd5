# The browser build (emscripten, WebGL2): the dependencies scripts/web-deps put in
# PARKFX_WEB_DEPS, as the targets the desktop build finds on the system, so src/ and apps/
# build unchanged. Debian's header-only libraries are copies; ImGui and meshoptimizer are
# compiled from Debian's source packages; stb's and tinyobjloader's implementations are
# compiled from their headers (apps/web/Libraries.cpp); GL and GLFW are emscripten's.

set(PARKFX_WEB_DEPS "${PROJECT_SOURCE_DIR}/build/web-deps" CACHE PATH
    "what scripts/web-deps fetched (headers, Debian source packages)")
file(GLOB PARKFX_IMGUI_DIR LIST_DIRECTORIES true "${PARKFX_WEB_DEPS}/src/imgui-*")
file(GLOB PARKFX_MESHOPT_DIR LIST_DIRECTORIES true "${PARKFX_WEB_DEPS}/src/meshoptimizer-*")
if(NOT PARKFX_IMGUI_DIR OR NOT PARKFX_MESHOPT_DIR OR NOT EXISTS "${PARKFX_WEB_DEPS}/include")
    message(FATAL_ERROR "the browser build needs scripts/web-deps ${PARKFX_WEB_DEPS} first "
                        "(make web runs it)")
endif()

# Emscripten: C++ exceptions (parkfx reports bad input with them) and its GLFW.
add_compile_options(-fexceptions)
add_compile_definitions(GLFW_INCLUDE_NONE) # the GL header is gl/Gl.h's
add_link_options(-fexceptions -sUSE_GLFW=3)

add_library(parkfx_web_headers INTERFACE)
target_include_directories(parkfx_web_headers SYSTEM INTERFACE
    "${PARKFX_WEB_DEPS}/include" "${PARKFX_WEB_DEPS}/include/stb")
add_library(glm::glm ALIAS parkfx_web_headers)
add_library(nlohmann_json::nlohmann_json ALIAS parkfx_web_headers)
add_library(CLI11::CLI11 ALIAS parkfx_web_headers)
add_library(Threads::Threads INTERFACE IMPORTED)
add_library(PkgConfig::EPOXY INTERFACE IMPORTED) # the GL is emscripten's WebGL2

add_library(parkfx_web_libraries STATIC "${PROJECT_SOURCE_DIR}/apps/web/Libraries.cpp")
target_link_libraries(parkfx_web_libraries PUBLIC parkfx_web_headers)
add_library(PkgConfig::STB ALIAS parkfx_web_libraries)
add_library(tinyobjloader::tinyobjloader ALIAS parkfx_web_libraries)

file(GLOB PARKFX_MESHOPT_SOURCES "${PARKFX_MESHOPT_DIR}/src/*.cpp")
add_library(parkfx_web_meshoptimizer STATIC ${PARKFX_MESHOPT_SOURCES})
target_include_directories(parkfx_web_meshoptimizer SYSTEM PUBLIC "${PARKFX_MESHOPT_DIR}/src")
add_library(meshoptimizer::meshoptimizer ALIAS parkfx_web_meshoptimizer)

add_library(parkfx_web_imgui STATIC
    "${PARKFX_IMGUI_DIR}/imgui.cpp" "${PARKFX_IMGUI_DIR}/imgui_draw.cpp"
    "${PARKFX_IMGUI_DIR}/imgui_tables.cpp" "${PARKFX_IMGUI_DIR}/imgui_widgets.cpp"
    "${PARKFX_IMGUI_DIR}/misc/cpp/imgui_stdlib.cpp"
    "${PARKFX_IMGUI_DIR}/backends/imgui_impl_glfw.cpp"
    "${PARKFX_IMGUI_DIR}/backends/imgui_impl_opengl3.cpp")
target_include_directories(parkfx_web_imgui SYSTEM PUBLIC "${PARKFX_IMGUI_DIR}"
    "${PARKFX_IMGUI_DIR}/backends" "${PARKFX_IMGUI_DIR}/misc/cpp")
