# The Windows build's tests besides the GoogleTest executables (which ctest runs under wine
# through CMAKE_CROSSCOMPILING_EMULATOR): shell scripts run on Linux that drive parkfx.exe
# with wine, beside the Linux build's parkfx and parkfx_image_check (make build). All of
# them run on the one Xvfb display scripts/windows-test starts.

set(PARKFX_LINUX_BUILD "${PROJECT_SOURCE_DIR}/build/release" CACHE PATH
    "the Linux build whose parkfx and parkfx_image_check the Windows tests compare with")
set(PARKFX_WINDOWS_TESTS "${CMAKE_CURRENT_SOURCE_DIR}/windows")
set(PARKFX_LINUX_CHECK "${PARKFX_LINUX_BUILD}/tests/parkfx_image_check")

# Every preset as the Linux build renders it; bad input with the same exit code and message.
add_test(NAME windows-presets
    COMMAND "${PARKFX_WINDOWS_TESTS}/presets.sh" "$<TARGET_FILE:parkfx>"
            "${PARKFX_LINUX_BUILD}/parkfx" "${PARKFX_LINUX_CHECK}"
            "${CMAKE_CURRENT_BINARY_DIR}/presets")
# The viewer: a window under wine, 30 frames, its screenshot checked (the Linux smoke test's
# script, with wine for parkfx and the display already there).
file(GENERATE OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/parkfx-wine"
    CONTENT "#!/bin/sh\nexec wine \"$<TARGET_FILE:parkfx>\" \"$@\"\n"
    FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE
                     WORLD_READ WORLD_EXECUTE)
add_test(NAME windows-viewer-smoke
    COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/smoke/viewer-smoke.sh"
            "${CMAKE_CURRENT_BINARY_DIR}/parkfx-wine" "${PARKFX_LINUX_CHECK}"
            "${CMAKE_CURRENT_BINARY_DIR}/viewer-smoke.png" "${PARKFX_WINDOWS_TESTS}/same-display")
# The zip: unpacked alone, its parkfx.exe lists the presets.
add_test(NAME windows-zip
    COMMAND "${PARKFX_WINDOWS_TESTS}/zip.sh" "${CMAKE_BINARY_DIR}/parkfx-windows-x64.zip"
            "${CMAKE_CURRENT_BINARY_DIR}/zip")
set_tests_properties(windows-presets windows-viewer-smoke windows-zip PROPERTIES
    LABELS windows TIMEOUT 600
    ENVIRONMENT "PARKFX_CACHE_DIR=${CMAKE_CURRENT_BINARY_DIR}/parkfx-cache")
