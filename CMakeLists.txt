cmake_minimum_required(VERSION 3.25)
project(parkfx VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(PARKFX_BUILD_TESTS "Build the unit and GL tests" ON)
option(PARKFX_BUILD_VIEWER "Build the GLFW + ImGui viewer" ON)
option(PARKFX_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; the sanitize preset)" OFF)
option(PARKFX_PCH "Precompile the headers most files include (the sanitize preset's)" OFF)
option(PARKFX_WERROR "Treat compiler warnings in parkfx's own code as errors (CI)" OFF)

if(EMSCRIPTEN)
    # The browser (make web): no tests here, the page is tested in a browser (tests/web).
    set(PARKFX_BUILD_TESTS OFF)
    include(cmake/Web.cmake)
else()
    if(PARKFX_WINDOWS_CROSS AND NOT EXISTS "${PARKFX_WINDOWS_DEPS}/prefix/share/imgui")
        message(FATAL_ERROR "the Windows cross-build needs its libraries built first: "
                            "scripts/windows-deps (make windows runs it)")
    endif()
    include(cmake/Dependencies.cmake)
    if(WIN32)
        # Windows (make windows cross-builds it with mingw-w64).
        include(cmake/Windows.cmake)
    endif()
endif()

add_library(parkfx_warnings INTERFACE)
target_compile_options(parkfx_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       -Wno-sign-conversion)
if(PARKFX_WERROR)
    target_compile_options(parkfx_warnings INTERFACE -Werror)
endif()

# The headers most files include, compiled once per target: the JSON library comes with
# core/Params.h into most of them. With clang this halves the sanitizers' build on two
# cores (276 -> 147 s); GCC's builds take longer with it (258 -> 277 s), so it is off there.
function(parkfx_precompile target)
    if(PARKFX_PCH)
        target_precompile_headers(${target} PRIVATE <algorithm> <array> <cmath> <filesystem>
            <memory> <string> <vector> <glm/glm.hpp> <glm/gtc/matrix_transform.hpp>
            <nlohmann/json.hpp> ${ARGN})
    endif()
endfunction()

add_subdirectory(src)
add_subdirectory(apps)

if(PARKFX_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
endif()
