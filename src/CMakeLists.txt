# parkfx_engine: everything but the window and the command line.

file(GLOB_RECURSE PARKFX_ENGINE_SOURCES CONFIGURE_DEPENDS
     "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp" "${CMAKE_CURRENT_SOURCE_DIR}/*.h")
# The headless context: EGL on Linux (gl/HeadlessContext.cpp), a hidden GLFW window on
# Windows (gl/HeadlessWindow.cpp); the browser's context is its page's canvas (apps/web).
if(EMSCRIPTEN OR WIN32)
    list(REMOVE_ITEM PARKFX_ENGINE_SOURCES "${CMAKE_CURRENT_SOURCE_DIR}/gl/HeadlessContext.cpp")
endif()
if(NOT WIN32)
    list(REMOVE_ITEM PARKFX_ENGINE_SOURCES "${CMAKE_CURRENT_SOURCE_DIR}/gl/HeadlessWindow.cpp")
endif()

file(GLOB_RECURSE PARKFX_SHADER_FILES CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/shaders/*")
file(GLOB PARKFX_PRESET_FILES CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/assets/presets/*.json")
file(GLOB PARKFX_ASSET_FILES CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/assets/paint/*.png")
set(PARKFX_EMBEDDED "${CMAKE_CURRENT_BINARY_DIR}/generated/EmbeddedResources.cpp")
add_custom_command(
    OUTPUT "${PARKFX_EMBEDDED}"
    COMMAND "${CMAKE_COMMAND}" -DOUTPUT=${PARKFX_EMBEDDED}
            -DSHADER_DIR=${PROJECT_SOURCE_DIR}/shaders
            -DPRESET_DIR=${PROJECT_SOURCE_DIR}/assets/presets
            -DASSET_DIR=${PROJECT_SOURCE_DIR}/assets
            -P "${PROJECT_SOURCE_DIR}/cmake/Embed.cmake"
    DEPENDS ${PARKFX_SHADER_FILES} ${PARKFX_PRESET_FILES} ${PARKFX_ASSET_FILES}
            "${PROJECT_SOURCE_DIR}/cmake/Embed.cmake"
    COMMENT "Embedding shaders, presets and assets"
    VERBATIM)

add_library(parkfx_engine STATIC ${PARKFX_ENGINE_SOURCES} "${PARKFX_EMBEDDED}")
parkfx_precompile(parkfx_engine)
target_include_directories(parkfx_engine PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(parkfx_engine
    PUBLIC PkgConfig::EPOXY glm::glm nlohmann_json::nlohmann_json Threads::Threads
    PRIVATE parkfx_stb tinyobjloader::tinyobjloader meshoptimizer::meshoptimizer
            parkfx_warnings)
if(WIN32)
    target_link_libraries(parkfx_engine PRIVATE glfw)
endif()
target_compile_definitions(parkfx_engine PUBLIC
    PARKFX_SOURCE_SHADER_DIR="${PROJECT_SOURCE_DIR}/shaders"
    PARKFX_SOURCE_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets")
