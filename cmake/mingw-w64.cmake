# The Windows cross-build (make windows, docs/windows.md): Debian's mingw-w64 GCC with the
# posix thread model (std::thread, std::mutex), 64-bit. PARKFX_WINDOWS_DEPS/prefix is where
# scripts/windows-deps installed the libraries as a package manager on Windows would; only
# it and mingw's own sysroot are searched (CMake packages, headers, libraries, pkg-config
# files), so no Linux library or header enters the build. ctest runs the test executables
# through wine (CMAKE_CROSSCOMPILING_EMULATOR).

set(CMAKE_SYSTEM_NAME Windows)
set(CMAKE_SYSTEM_PROCESSOR x86_64)
set(PARKFX_MINGW x86_64-w64-mingw32)
set(CMAKE_C_COMPILER ${PARKFX_MINGW}-gcc-posix)
set(CMAKE_CXX_COMPILER ${PARKFX_MINGW}-g++-posix)
set(CMAKE_RC_COMPILER ${PARKFX_MINGW}-windres)

if(NOT PARKFX_WINDOWS_DEPS)
    get_filename_component(PARKFX_WINDOWS_DEPS "${CMAKE_CURRENT_LIST_DIR}/../build/windows-deps"
                           ABSOLUTE)
endif()
set(PARKFX_WINDOWS_DEPS "${PARKFX_WINDOWS_DEPS}" CACHE PATH
    "what scripts/windows-deps built (prefix/) and fetched (src/, include/)")
list(APPEND CMAKE_TRY_COMPILE_PLATFORM_VARIABLES PARKFX_WINDOWS_DEPS)
set(CMAKE_FIND_ROOT_PATH /usr/${PARKFX_MINGW} "${PARKFX_WINDOWS_DEPS}/prefix")
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
set(ENV{PKG_CONFIG_LIBDIR} "${PARKFX_WINDOWS_DEPS}/prefix/lib/pkgconfig")
set(ENV{PKG_CONFIG_PATH} "")
set(PARKFX_WINDOWS_CROSS ON)

# One .exe that imports only Windows' own DLLs: the C and C++ runtimes linked in.
set(CMAKE_EXE_LINKER_FLAGS_INIT "-static -static-libgcc -static-libstdc++")
set(CMAKE_CROSSCOMPILING_EMULATOR wine)
