# Two front ends of the one Renderer, linked into one binary (parkfx) by its dispatcher:
#   common  parkfx_app     the command line and what both front ends do around the Renderer
#   cli     parkfx_cli     the headless subcommands
#   viewer  parkfx_viewer  the window
#   parkfx  parkfx         main(): the one place that calls both
# cli and viewer never include or link each other (the layers test, tests/tools).

# common/System.h: one file per platform.
if(WIN32)
    set(PARKFX_SYSTEM common/SystemWindows.cpp)
else()
    set(PARKFX_SYSTEM common/SystemPosix.cpp)
endif()
add_library(parkfx_app STATIC common/CommandLine.cpp common/FrontEnd.cpp ${PARKFX_SYSTEM})
parkfx_precompile(parkfx_app)
target_include_directories(parkfx_app PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(parkfx_app PUBLIC parkfx_engine PRIVATE CLI11::CLI11 parkfx_warnings)

if(EMSCRIPTEN) # the browser's page is the viewer alone
    add_subdirectory(web)
    return()
endif()

if(WIN32) # record's child process (cli/VideoEncoder.h)
    set(PARKFX_VIDEO_PROCESS cli/VideoEncoderWindows.cpp)
else()
    set(PARKFX_VIDEO_PROCESS cli/VideoEncoderPosix.cpp)
endif()
add_library(parkfx_cli STATIC cli/Commands.cpp cli/Bench.cpp cli/Soak.cpp cli/Record.cpp
                              cli/VideoEncoder.cpp ${PARKFX_VIDEO_PROCESS})
parkfx_precompile(parkfx_cli)
target_link_libraries(parkfx_cli PUBLIC parkfx_app PRIVATE parkfx_warnings)

if(PARKFX_BUILD_VIEWER)
    add_library(parkfx_viewer STATIC viewer/Viewer.cpp viewer/Panels.cpp viewer/Window.cpp
                viewer/Desktop.cpp)
    target_link_libraries(parkfx_viewer PUBLIC parkfx_app parkfx_imgui_backends
                          PRIVATE parkfx_warnings)
else()
    add_library(parkfx_viewer STATIC viewer/NoViewer.cpp)
    target_link_libraries(parkfx_viewer PUBLIC parkfx_app PRIVATE parkfx_warnings)
endif()

if(WIN32) # the process's memory (common/SystemWindows.cpp)
    target_link_libraries(parkfx_app PRIVATE psapi)
endif()
add_executable(parkfx parkfx/main.cpp ${PARKFX_RESOURCES})
target_link_libraries(parkfx PRIVATE parkfx_cli parkfx_viewer parkfx_app parkfx_warnings)
# The binary sits at the top of the build directory, where the README says.
set_target_properties(parkfx PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}")
