# The browser's viewer (make web): the desktop viewer's session and panels with the
# browser's window, platform and page, as build/web/index.html, index.js, index.wasm and
# index.data (the UI font).

add_executable(parkfx_web WebMain.cpp Browser.cpp ../viewer/Viewer.cpp ../viewer/Panels.cpp
               ../viewer/Window.cpp)
target_include_directories(parkfx_web PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/..")
target_link_libraries(parkfx_web PRIVATE parkfx_app parkfx_source_imgui parkfx_warnings)
set(PARKFX_WEB_SITE "${PROJECT_SOURCE_DIR}/build/web" CACHE PATH "where make web puts the page")
set_target_properties(parkfx_web PROPERTIES OUTPUT_NAME index SUFFIX ".html"
                      RUNTIME_OUTPUT_DIRECTORY "${PARKFX_WEB_SITE}")
set(PARKFX_UI_FONT /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf)
target_link_options(parkfx_web PRIVATE
    -lembind -sMIN_WEBGL_VERSION=2 -sMAX_WEBGL_VERSION=2 -sALLOW_MEMORY_GROWTH=1
    -sEXPORTED_RUNTIME_METHODS=ccall,cwrap,FS -sEXPORTED_FUNCTIONS=_main
    -sMINIFY_HTML=0 -sINITIAL_MEMORY=134217728
    "--shell-file=${CMAKE_CURRENT_SOURCE_DIR}/shell.html"
    "--preload-file=${PARKFX_UI_FONT}@/fonts/DejaVuSans.ttf")
set_property(TARGET parkfx_web APPEND PROPERTY LINK_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/shell.html")
# EM_ASM's JavaScript names its arguments $0, $1.
set_source_files_properties(Browser.cpp PROPERTIES COMPILE_OPTIONS -Wno-dollar-in-identifier-extension)
