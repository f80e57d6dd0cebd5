find_package(GTest REQUIRED)
include(GoogleTest)

# A GoogleTest executable's tests for ctest: one test each (discovered from the executable)
# here; under wine (Windows, tests/windows) the executable in SHARDS parts, as each wine
# process start costs seconds.
function(parkfx_add_gtests target label shards)
    if(WIN32)
        foreach(i RANGE 1 ${shards})
            math(EXPR index "${i} - 1")
            add_test(NAME ${target}-${i}-of-${shards} COMMAND ${target} --gtest_brief=1
                     WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
            set_tests_properties(${target}-${i}-of-${shards} PROPERTIES LABELS ${label}
                TIMEOUT 300 ENVIRONMENT "GTEST_TOTAL_SHARDS=${shards};GTEST_SHARD_INDEX=${index}")
        endforeach()
    else()
        gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60
            WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}"
            PROPERTIES LABELS ${label} TIMEOUT 120 ${ARGN})
    endif()
endfunction()

# Unit tests: no GL.
file(GLOB PARKFX_UNIT_TESTS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp")
add_executable(parkfx_unit_tests ${PARKFX_UNIT_TESTS} ${PARKFX_RESOURCES})
parkfx_precompile(parkfx_unit_tests <gtest/gtest.h>)
target_link_libraries(parkfx_unit_tests PRIVATE parkfx_app GTest::gtest_main parkfx_warnings)
parkfx_add_gtests(parkfx_unit_tests unit 1)

# GL tests: headless EGL (llvmpipe in CI), small sizes.
file(GLOB PARKFX_GL_TESTS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/gl/*.cpp")
add_executable(parkfx_gl_tests ${PARKFX_GL_TESTS} ${PARKFX_RESOURCES})
parkfx_precompile(parkfx_gl_tests <gtest/gtest.h>)
target_link_libraries(parkfx_gl_tests PRIVATE parkfx_engine GTest::gtest_main parkfx_warnings)
target_compile_definitions(parkfx_gl_tests PRIVATE
    PARKFX_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden")
parkfx_add_gtests(parkfx_gl_tests gl 4)
# The two test executables every platform builds, without the program:
# cmake --build DIR --target parkfx-tests (make windows builds them with everything).
add_custom_target(parkfx-tests DEPENDS parkfx_unit_tests parkfx_gl_tests)

if(WIN32) # Windows: the command line, the viewer and the zip are tested from Linux
    if(PARKFX_WINDOWS_CROSS) # (make windows-test; a build on Windows has the two above)
        include(windows/Tests.cmake)
    endif()
    return()
endif()

# No allocation per frame: an executable of its own, as it replaces the global operator new
# to count (not with AddressSanitizer, whose runtime replaces it too).
string(FIND "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_RELWITHDEBINFO}" "sanitize=address" PARKFX_ASAN)
if(PARKFX_ASAN EQUAL -1)
    add_executable(parkfx_alloc_tests alloc/FrameAllocationTest.cpp gl/GlTestSupport.cpp)
    target_link_libraries(parkfx_alloc_tests PRIVATE parkfx_engine GTest::gtest_main
                          parkfx_warnings)
    target_compile_definitions(parkfx_alloc_tests PRIVATE
        PARKFX_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden")
    set_target_properties(parkfx_alloc_tests PROPERTIES ENABLE_EXPORTS ON) # names in its traces
    gtest_discover_tests(parkfx_alloc_tests DISCOVERY_TIMEOUT 60
        WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}"
        PROPERTIES LABELS gl TIMEOUT 120)
endif()

# --- CLI, lint and smoke tests ---
# The shader lint: every program variant through glslangValidator (strict GLSL 3.30), no GL.
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)
add_executable(parkfx_shader_lint tools/ShaderLint.cpp support/Process.cpp)
target_link_libraries(parkfx_shader_lint PRIVATE parkfx_engine parkfx_warnings)
add_test(NAME shader-lint COMMAND parkfx_shader_lint "${GLSLANG_VALIDATOR}")
add_test(NAME shader-lint-self-test COMMAND parkfx_shader_lint "${GLSLANG_VALIDATOR}" --self-test)
set_tests_properties(shader-lint shader-lint-self-test PROPERTIES LABELS lint TIMEOUT 120)

# The layers (docs/architecture.md): the front ends never include or link each other, the
# engine never includes apps/, src/gl, src/core and src/scene never include render/ or
# effects/. The self-test proves each rule still catches what it forbids.
add_test(NAME check-layers
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/tools/check-layers.sh" "${PROJECT_SOURCE_DIR}")
add_test(NAME check-layers-self-test
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/tools/check-layers.sh" --self-test)
set_tests_properties(check-layers check-layers-self-test PROPERTIES LABELS lint TIMEOUT 60)

# Image statistics for the smoke test: fails on missing, wrongly sized or uniform images.
add_executable(parkfx_image_check tools/ImageCheck.cpp)
target_link_libraries(parkfx_image_check PRIVATE parkfx_engine parkfx_warnings)

# The viewer in a real window under Xvfb, its screenshot checked.
if(PARKFX_BUILD_VIEWER)
    find_program(XVFB_RUN xvfb-run REQUIRED)
    add_test(NAME viewer-smoke
        COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/smoke/viewer-smoke.sh" "$<TARGET_FILE:parkfx>"
                "$<TARGET_FILE:parkfx_image_check>" "${CMAKE_CURRENT_BINARY_DIR}/viewer-smoke.png"
                "${XVFB_RUN}")
    set_tests_properties(viewer-smoke PROPERTIES LABELS smoke TIMEOUT 180)
    # The panel at the monitor's content scale (Xft.dpi under Xvfb) and at --ui-scale.
    add_test(NAME viewer-ui-scale
        COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/smoke/viewer-ui-scale.sh" "$<TARGET_FILE:parkfx>"
                "${XVFB_RUN}")
    set_tests_properties(viewer-ui-scale PROPERTIES LABELS smoke TIMEOUT 300)
    set_tests_properties(viewer-smoke viewer-ui-scale PROPERTIES
        ENVIRONMENT "PARKFX_CACHE_DIR=${CMAKE_CURRENT_BINARY_DIR}/parkfx-cache")
endif()

# The real parkfx binary run with good and bad command lines.
add_executable(parkfx_cli_tests cli/CliTest.cpp cli/BadInputTest.cpp support/Process.cpp)
parkfx_precompile(parkfx_cli_tests <gtest/gtest.h>)
target_link_libraries(parkfx_cli_tests PRIVATE parkfx_engine GTest::gtest_main parkfx_warnings)
target_compile_definitions(parkfx_cli_tests PRIVATE PARKFX_BINARY="$<TARGET_FILE:parkfx>")
add_dependencies(parkfx_cli_tests parkfx)
# The program cache of every parkfx the tests run is the build's, not the user's.
gtest_discover_tests(parkfx_cli_tests DISCOVERY_TIMEOUT 60
    WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}"
    PROPERTIES LABELS cli TIMEOUT 120
               ENVIRONMENT "PARKFX_CACHE_DIR=${CMAKE_CURRENT_BINARY_DIR}/parkfx-cache")

# The soak run, short (a warm-up and two laps of 100 frames of the `all` preset at 64x48): no GL
# object may be left over (the 10,000-frame run is `parkfx soak`, docs/robustness.md).
add_test(NAME soak COMMAND parkfx soak --frames 200 --size 64x48)
# The longest test: started first (COST), so the others run beside it.
set_tests_properties(soak PROPERTIES LABELS soak TIMEOUT 300 COST 10000
    ENVIRONMENT "PARKFX_CACHE_DIR=${CMAKE_CURRENT_BINARY_DIR}/parkfx-cache")

# Fuzz targets (tests/fuzz). In every build each one's replay runs its corpus, in which every
# input a fuzzing run found to fail is kept as a regression (a plain test, label unit, so the
# sanitizer run has it too). With PARKFX_FUZZ (clang, the sanitize preset) they are libFuzzer
# binaries as well, which scripts/fuzz runs for a bounded time.
set(PARKFX_FUZZ_DIR "${CMAKE_CURRENT_SOURCE_DIR}/fuzz")
foreach(target Preset Obj Image)
    string(TOLOWER ${target} name)
    add_executable(parkfx_fuzz_${name}_replay fuzz/Fuzz${target}.cpp fuzz/Replay.cpp)
    target_link_libraries(parkfx_fuzz_${name}_replay PRIVATE parkfx_engine parkfx_warnings)
    add_test(NAME fuzz-replay-${name}
             COMMAND parkfx_fuzz_${name}_replay "${PARKFX_FUZZ_DIR}/corpus/${name}")
    set_tests_properties(fuzz-replay-${name} PROPERTIES LABELS unit TIMEOUT 120)
    if(PARKFX_FUZZ)
        add_executable(parkfx_fuzz_${name} fuzz/Fuzz${target}.cpp)
        target_link_libraries(parkfx_fuzz_${name} PRIVATE parkfx_engine parkfx_warnings)
        target_link_options(parkfx_fuzz_${name} PRIVATE -fsanitize=fuzzer)
    endif()
endforeach()
