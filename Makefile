# The two commands of the README's Quick start, and a few more.
#   make demo    bootstrap, build, and run the main job
#   make check   bootstrap, build, and run the tests
#   make tsan    the real-time daemon test on a ThreadSanitizer build of tactusd
#   make results [FAMILY="f1 f2"]   rerun what is stale of the published results and
#                render docs/results.md and the README from results/data (hours; resumable)
# Both configure and build as needed; BUILD_DIR, JOBS and CMAKE_ARGS (extra configure
# arguments, used when build/ is first configured) may be overridden.

BUILD_DIR ?= build
BUILD_TYPE ?= RelWithDebInfo
JOBS ?= $(shell nproc)
CTEST_ARGS ?=

.PHONY: demo check tsan results slurm-test build configure bootstrap bench format tidy clean

bootstrap:
	@scripts/bootstrap.sh

$(BUILD_DIR)/build.ninja: | bootstrap
	cmake -S . -B $(BUILD_DIR) -G Ninja -DCMAKE_BUILD_TYPE=$(BUILD_TYPE) $(CMAKE_ARGS)

configure: $(BUILD_DIR)/build.ninja

build: bootstrap configure
	cmake --build $(BUILD_DIR) -j $(JOBS)

# The default headless scenario: progress on stderr, the JSON summary on stdout,
# summary.json and trajectory.csv in $(BUILD_DIR)/scenario (docs/scenarios.md).
# It builds only the `tactus` command (and what it links); `make check` builds the rest.
demo: bootstrap configure
	cmake --build $(BUILD_DIR) -j $(JOBS) --target tactus
	$(BUILD_DIR)/apps/tactus/tactus scenario config/scenarios/acquire_ball.yaml --json --out $(BUILD_DIR)/scenario

check: build
	ctest --test-dir $(BUILD_DIR) --output-on-failure -j $(JOBS) -LE slow $(CTEST_ARGS)

# The real-time daemon (three threads) under ThreadSanitizer, driven over LCM
# by the normal build's CLI: only tactusd and what it links are instrumented
# and built (-O1: TSan's own advice, and a quicker compile).
TSAN_DIR ?= $(BUILD_DIR)-tsan
tsan: build
	cmake -S . -B $(TSAN_DIR) -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTACTUS_TSAN=ON \
	  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" > /dev/null
	cmake --build $(TSAN_DIR) -j $(JOBS) --target tactusd
	tests/apps/daemon_tsan_test.sh $(TSAN_DIR)/apps/tactusd/tactusd $(BUILD_DIR)/apps/tactus/tactus config

# Every scenario a published figure comes from (results/families.yaml), the
# stale (scenario, seed) runs only, JOBS at a time; then the docs from the data.
FAMILY ?=
results: build
	python3 scripts/results.py run $(foreach f,$(FAMILY),--family $(f)) --jobs $(JOBS)
	python3 scripts/results.py render

# A sweep as a Slurm job array on a single-node Slurm the test starts itself.
slurm-test: build
	scripts/bootstrap.sh --slurm
	ctest --test-dir $(BUILD_DIR) --output-on-failure -L slurm

bench: build
	@for b in $(BUILD_DIR)/tests/benchmarks/tactus_bench_*; do \
	  echo "== $$b"; $$b --benchmark_min_time=0.2 || exit 1; done

format:
	git ls-files '*.h' '*.cc' | xargs clang-format -i

tidy: configure
	git ls-files 'src/*.cc' 'apps/*.cc' | xargs clang-tidy -p $(BUILD_DIR) --quiet

clean:
	rm -rf $(BUILD_DIR)
