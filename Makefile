# The README's commands. Each installs missing Debian packages first, then
# configures (CMake preset "release", Ninja) and builds.

JOBS ?= $(shell nproc 2>/dev/null || echo 2)
BUILD := build/release

.PHONY: all build demo test deps gallery sanitize fuzz clean

all: build

deps:
	@scripts/setup-deps

build: deps
	@cmake --preset release >/dev/null
	@cmake --build --preset release -j $(JOBS)

demo: build
	@scripts/demo $(BUILD)/parkfx

gallery: build
	@$(BUILD)/parkfx gallery -o out/gallery

test: build
	@ctest --preset release -j $(JOBS)

# docs/robustness.md: ASan + UBSan unit and GL tests (clang), and each fuzz target for
# FUZZ_SECONDS.
FUZZ_SECONDS ?= 20

sanitize: deps
	@JOBS=$(JOBS) scripts/sanitize

fuzz: deps
	@JOBS=$(JOBS) scripts/fuzz $(FUZZ_SECONDS)

clean:
	rm -rf build out
