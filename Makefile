# The README's commands. Each installs missing Debian packages first, then
# configures (CMake preset "release", Ninja) and builds.

JOBS ?= $(shell nproc 2>/dev/null || echo 2)
BUILD := build/release
# WERROR=1 (CI): compiler warnings in parkfx's own code fail the build.
WERROR ?= 0
CMAKE_FLAGS := -DPARKFX_WERROR=$(if $(filter 1,$(WERROR)),ON,OFF)

.PHONY: all build demo test deps gallery sanitize fuzz format check-format web web-test web-bench windows windows-test clean

all: build

deps:
	@scripts/setup-deps

build: deps
	@cmake --preset release $(CMAKE_FLAGS) >/dev/null
	@cmake --build --preset release -j $(JOBS)

demo: build
	@scripts/demo $(BUILD)/parkfx

gallery: build
	@$(BUILD)/parkfx gallery -o out/gallery

test: build
	@ctest --preset release -j $(JOBS)

# docs/web.md: the browser's page in build/web, and its tests in headless Chromium (the
# native build renders the images they compare with).
web: deps
	@scripts/setup-deps web
	@JOBS=$(JOBS) CMAKE_FLAGS="$(CMAKE_FLAGS)" scripts/web-build

web-test: build web
	@scripts/web-test

# docs/web.md's figures: frame times per preset beside native llvmpipe, the start-up.
web-bench: build web
	@scripts/web-test --bench

# docs/windows.md: parkfx.exe and build/windows/parkfx-windows-x64.zip, cross-built with
# mingw-w64; its tests under wine on Xvfb (they compare with the native build's images).
windows: deps
	@scripts/setup-deps windows
	@JOBS=$(JOBS) CMAKE_FLAGS="$(CMAKE_FLAGS)" scripts/windows-build

windows-test: build windows
	@JOBS=$(JOBS) scripts/windows-test

# docs/robustness.md: ASan + UBSan unit and GL tests (clang), and each fuzz target for
# FUZZ_SECONDS.
FUZZ_SECONDS ?= 20

sanitize: deps
	@JOBS=$(JOBS) CMAKE_FLAGS="$(CMAKE_FLAGS)" scripts/sanitize

fuzz: deps
	@JOBS=$(JOBS) CMAKE_FLAGS="$(CMAKE_FLAGS)" scripts/fuzz $(FUZZ_SECONDS)

# clang-format on every C++ file of the project: `format` rewrites them, `check-format`
# fails (naming the files) where one differs from .clang-format's layout.
format: deps
	@scripts/format

check-format: deps
	@scripts/format --check

clean:
	rm -rf build out
