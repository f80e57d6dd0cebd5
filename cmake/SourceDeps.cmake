# The libraries the browser build compiles itself, as the targets the Linux and Windows
# builds find as packages (cmake/Dependencies.cmake), so src/ and apps/ build unchanged:
# from PARKFX_DEPS_DIR (what scripts/web-deps fetched), Debian's header-only libraries as
# copies, ImGui and meshoptimizer from Debian's source packages, stb's and tinyobjloader's
# implementations from their headers (StbImplementation.cpp, TinyObjLoaderImplementation.cpp).

file(GLOB PARKFX_IMGUI_DIR LIST_DIRECTORIES true "${PARKFX_DEPS_DIR}/src/imgui-*")
file(GLOB PARKFX_MESHOPT_DIR LIST_DIRECTORIES true "${PARKFX_DEPS_DIR}/src/meshoptimizer-*")
if(NOT PARKFX_IMGUI_DIR OR NOT PARKFX_MESHOPT_DIR OR NOT EXISTS "${PARKFX_DEPS_DIR}/include")
    message(FATAL_ERROR "this build needs the sources scripts/web-deps puts in "
                        "${PARKFX_DEPS_DIR} first (make web and make windows run it)")
endif()

add_library(parkfx_source_headers INTERFACE)
target_include_directories(parkfx_source_headers SYSTEM INTERFACE
    "${PARKFX_DEPS_DIR}/include" "${PARKFX_DEPS_DIR}/include/stb")
add_library(glm::glm ALIAS parkfx_source_headers)
add_library(nlohmann_json::nlohmann_json ALIAS parkfx_source_headers)
add_library(CLI11::CLI11 ALIAS parkfx_source_headers)

add_library(parkfx_source_libraries STATIC "${CMAKE_CURRENT_LIST_DIR}/StbImplementation.cpp"
            "${CMAKE_CURRENT_LIST_DIR}/TinyObjLoaderImplementation.cpp")
target_link_libraries(parkfx_source_libraries PUBLIC parkfx_source_headers)
add_library(parkfx_stb ALIAS parkfx_source_libraries)
add_library(tinyobjloader::tinyobjloader ALIAS parkfx_source_libraries)

file(GLOB PARKFX_MESHOPT_SOURCES "${PARKFX_MESHOPT_DIR}/src/*.cpp")
add_library(parkfx_source_meshoptimizer STATIC ${PARKFX_MESHOPT_SOURCES})
target_include_directories(parkfx_source_meshoptimizer SYSTEM PUBLIC "${PARKFX_MESHOPT_DIR}/src")
add_library(meshoptimizer::meshoptimizer ALIAS parkfx_source_meshoptimizer)

add_library(parkfx_source_imgui STATIC
    "${PARKFX_IMGUI_DIR}/imgui.cpp" "${PARKFX_IMGUI_DIR}/imgui_draw.cpp"
    "${PARKFX_IMGUI_DIR}/imgui_tables.cpp" "${PARKFX_IMGUI_DIR}/imgui_widgets.cpp"
    "${PARKFX_IMGUI_DIR}/misc/cpp/imgui_stdlib.cpp"
    "${PARKFX_IMGUI_DIR}/backends/imgui_impl_glfw.cpp"
    "${PARKFX_IMGUI_DIR}/backends/imgui_impl_opengl3.cpp")
target_include_directories(parkfx_source_imgui SYSTEM PUBLIC "${PARKFX_IMGUI_DIR}"
    "${PARKFX_IMGUI_DIR}/backends" "${PARKFX_IMGUI_DIR}/misc/cpp")
