# The README's commands. Each installs missing Debian packages first, then
# configures (CMake preset "release", Ninja) and builds.

JOBS ?= $(shell nproc 2>/dev/null || echo 2)
BUILD := build/release

.PHONY: all build demo test deps gallery clean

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

clean:
	rm -rf build out
