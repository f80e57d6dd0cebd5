find_package(GTest REQUIRED)
include(GoogleTest)

# Unit tests: no GL.
file(GLOB PARKFX_UNIT_TESTS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp")
add_executable(parkfx_unit_tests ${PARKFX_UNIT_TESTS})
target_link_libraries(parkfx_unit_tests PRIVATE parkfx_cli GTest::gtest_main parkfx_warnings)
gtest_discover_tests(parkfx_unit_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# GL tests: headless EGL (llvmpipe in CI), small sizes.
file(GLOB PARKFX_GL_TESTS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/gl/*.cpp")
add_executable(parkfx_gl_tests ${PARKFX_GL_TESTS})
target_link_libraries(parkfx_gl_tests PRIVATE parkfx_engine GTest::gtest_main parkfx_warnings)
gtest_discover_tests(parkfx_gl_tests DISCOVERY_TIMEOUT 60
    WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}"
    PROPERTIES LABELS gl TIMEOUT 120)
