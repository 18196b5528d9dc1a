# The README's commands. Each target installs missing Debian packages first, so on a fresh Debian 12
# machine `make test` or `make demo` alone does everything.
BUILD_DIR ?= build
ASAN_DIR ?= build-asan
JOBS ?= 2
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=RelWithDebInfo

.PHONY: all deps build test test-asan bench demo clean

all: build

deps:
	bash scripts/install_deps.sh

$(BUILD_DIR)/build.ninja:
	cmake -S . -B $(BUILD_DIR) -G Ninja $(CMAKE_FLAGS)

build: deps $(BUILD_DIR)/build.ninja
	cmake --build $(BUILD_DIR) -j$(JOBS)

test: build
	cd $(BUILD_DIR) && ctest --output-on-failure -j$(JOBS) --timeout 600

# Unit tests (not the end-to-end ones) under AddressSanitizer + UndefinedBehaviorSanitizer.
test-asan: deps
	cmake -S . -B $(ASAN_DIR) -G Ninja -DCMAKE_BUILD_TYPE=Debug -DMVP_SANITIZE=ON -DMVP_BUILD_BENCHMARKS=OFF
	cmake --build $(ASAN_DIR) -j$(JOBS)
	cd $(ASAN_DIR) && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
	  ctest --output-on-failure -j$(JOBS) -L unit --timeout 900

bench: build
	bash scripts/run_benchmarks.sh $(BUILD_DIR)

demo: build
	bash scripts/demo.sh $(BUILD_DIR)

# libFuzzer runs of the DXF loader and the plan sidecar YAML, FUZZ_SECONDS each, in their own clang build.
FUZZ_DIR ?= build-fuzz
FUZZ_SECONDS ?= 30
.PHONY: fuzz
fuzz:
	bash scripts/install_deps.sh --fuzz
	CC=clang-14 CXX=clang++-14 cmake -S . -B $(FUZZ_DIR) -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMVP_FUZZ=ON \
	  -DMVP_BUILD_TESTS=OFF -DMVP_BUILD_BENCHMARKS=OFF
	cmake --build $(FUZZ_DIR) -j$(JOBS) --target fuzz_dxf_loader fuzz_plan_sidecar
	bash fuzz/run.sh $(FUZZ_DIR) $(FUZZ_SECONDS)

clean:
	rm -rf $(BUILD_DIR) $(ASAN_DIR)
