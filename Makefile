# groove: two commands on a fresh Debian 12 machine (as root, or with sudo):
#   make test   install what is missing, build, run the whole test suite through CTest, then make fuzz-ci
#   make demo   install, build, run the main scenario with every component as its own process
# Other targets: build, bench, clean. BUILD_DIR and JOBS can be overridden.
#   make soak   SOAK_MINUTES (30) minutes of the real-time V-groove walk forward and back: misses, latency, RSS (deploy/soak.sh; not in CI)
#   make envelope  the shipped sweeps of deploy/sweeps/ (terrain, robot, rates; groove-sweep) into BUILD_DIR/envelope/<name>/ (not in CI)
# Fuzzing and sanitizers (tests/fuzz/README.md), each in its own build folder:
#   make fuzz-ci    the libFuzzer targets (clang) for FUZZ_CI_SECONDS each; `make test` runs it after
#                   the CTest suite (the clang build ~2.5 min cold on 2 cores, the fuzzing ~1 min)
#   make fuzz       the same for FUZZ_SECONDS each (default 300)
#   make test-asan  the whole test suite built with ASan + UBSan (gcc), in ASAN_BUILD_DIR

BUILD_DIR ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=
SUDO := $(shell [ "$$(id -u)" -eq 0 ] || echo sudo)
# ccache hits across clones in different folders (CI builds a fresh clone).
export CCACHE_BASEDIR := $(CURDIR)

FUZZ_BUILD_DIR ?= build-fuzz
FUZZ_SECONDS ?= 300
FUZZ_CI_SECONDS ?= 8
ASAN_BUILD_DIR ?= build-asan

.PHONY: all deps configure build test demo bench clean fuzz-configure fuzz-build fuzz fuzz-ci test-asan soak

all: build

deps:
	@$(SUDO) deploy/install-deps.sh

configure: deps
	@cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release -DGROOVE_WERROR=ON $(CMAKE_FLAGS) > $(BUILD_DIR).configure.log 2>&1 \
	  || { cat $(BUILD_DIR).configure.log; exit 1; }
	@echo "configured $(BUILD_DIR) (log: $(BUILD_DIR).configure.log)"

build: configure
	@cmake --build $(BUILD_DIR) -j $(JOBS)

# The fuzzers' short run comes after the suite, and also when the suite failed, so that one CI run
# reports both; either failing fails `make test`.
test: build
	@cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS); suite=$$?; \
	  $(MAKE) --no-print-directory -C $(CURDIR) fuzz-ci; fuzzing=$$?; \
	  [ $$suite -eq 0 ] || echo "make test: the CTest suite failed (above)"; \
	  [ $$fuzzing -eq 0 ] || echo "make test: make fuzz-ci failed (above)"; \
	  [ $$suite -eq 0 ] && [ $$fuzzing -eq 0 ]

demo: build
	@deploy/demo.sh $(BUILD_DIR) $(ARGS)

soak: build
	@deploy/soak.sh $(BUILD_DIR)

# Every sweep runs even when one fails; ENVELOPE_ARGS go to each groove-sweep (e.g. --resume, --jobs 1).
.PHONY: envelope
envelope: build
	@status=0; for sweep in vgroove-terrain vgroove-robot vgroove-rates; do \
	  $(BUILD_DIR)/bin/groove-sweep deploy/sweeps/$$sweep.yaml --out $(BUILD_DIR)/envelope/$$sweep $(ENVELOPE_ARGS) || status=1; \
	done; exit $$status

bench: build
	@cmake --build $(BUILD_DIR) --target bench

clean:
	rm -rf $(BUILD_DIR) $(BUILD_DIR).configure.log

# libFuzzer needs clang; Debian's clang + libclang-rt-14-dev (deploy/install-deps.sh) provide it.
FUZZ_PROBE = probe=$$(mktemp) && echo 'extern "C" int LLVMFuzzerTestOneInput(const unsigned char*, unsigned long) { return 0; }' \
  | clang++ -x c++ -fsanitize=fuzzer -o $$probe - >/dev/null 2>&1; status=$$?; rm -f $$probe; [ $$status -eq 0 ]

# Debug info holds the build folder, which ccache then hashes: -fdebug-prefix-map makes it relative,
# so that a clone in another folder (CI) still hits the cache.
DEBUG_PREFIX_MAP := -fdebug-prefix-map=$(CURDIR)=.

# -O1 -g1 and no NDEBUG: Eigen's size and index checks stay on while fuzzing. Warnings are not
# errors in the instrumented builds: the default build enforces them, with gcc, for every file;
# clang's and the sanitizers' extra ones must not stop the fuzzing or the sanitized run.
fuzz-configure: deps
	@cmake -S . -B $(FUZZ_BUILD_DIR) -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 $(DEBUG_PREFIX_MAP)" -DGROOVE_FUZZ=ON -DGROOVE_BUILD_TESTS=OFF \
	  -DGROOVE_BUILD_BENCHMARKS=OFF -DGROOVE_WERROR=OFF \
	  > $(FUZZ_BUILD_DIR).configure.log 2>&1 || { cat $(FUZZ_BUILD_DIR).configure.log; exit 1; }
	@echo "configured $(FUZZ_BUILD_DIR) (log: $(FUZZ_BUILD_DIR).configure.log)"

fuzz-build: fuzz-configure
	@cmake --build $(FUZZ_BUILD_DIR) --target groove_fuzzers -j $(JOBS)

# One fuzzer at a time, so each gets the budget it is given.
fuzz: fuzz-build
	@cd $(FUZZ_BUILD_DIR) && FUZZ_SECONDS=$(FUZZ_SECONDS) ctest -L fuzz --output-on-failure \
	  --timeout $$(( $(FUZZ_SECONDS) + 300 ))

fuzz-ci:
	@if $(FUZZ_PROBE); then $(MAKE) --no-print-directory fuzz FUZZ_SECONDS=$(FUZZ_CI_SECONDS); \
	else echo "fuzz-ci: skipped: no clang++ here that links libFuzzer (-fsanitize=fuzzer)"; fi

# -O1 -g1: the optimisation ASan is documented with, and file and line in every report.
# new_delete_type_mismatch=0: Fast DDS 2.9 deletes its statistics writer (StatisticsWriterImpl,
# 88 bytes) through a 56-byte base when a DataWriter is deleted (inside libfastrtps, seen with a
# Publisher closing); every other ASan check stays on.
ASAN_TEST_OPTIONS ?= new_delete_type_mismatch=0
# Leaks inside OpenSSL under DDS Security with rejected peers: tests/sanitizers/lsan.supp says why.
LSAN_TEST_OPTIONS ?= suppressions=$(CURDIR)/tests/sanitizers/lsan.supp:print_suppressions=0
# Left out under ASan, for time: the three 2 m crawls (crawl_flat_2m, crawl_vgroove50_*_2m), each
# about 300 s of lockstep simulation in the normal build, within 900 s limits that ASan's slowdown
# would exceed. crawl_lockstep_deterministic still runs the same launch (bridge, wbc, planner,
# scenario) for 0.2 m, twice, under ASan. `make test-asan ASAN_CTEST_EXCLUDE=` runs them too.
ASAN_CTEST_EXCLUDE ?= ^crawl_.*_2m$$
# No NDEBUG: the debug-build checks of the model's and the QP's entry points (groove/types/check.hpp)
# and Eigen's own assertions are on under the sanitizers.
test-asan: deps
	@cmake -S . -B $(ASAN_BUILD_DIR) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 $(DEBUG_PREFIX_MAP)" \
	  -DGROOVE_SANITIZE=ON -DGROOVE_BUILD_BENCHMARKS=OFF -DGROOVE_WERROR=OFF > $(ASAN_BUILD_DIR).configure.log 2>&1 \
	  || { cat $(ASAN_BUILD_DIR).configure.log; exit 1; }
	@cmake --build $(ASAN_BUILD_DIR) -j $(JOBS)
	@cd $(ASAN_BUILD_DIR) && ASAN_OPTIONS=$(ASAN_TEST_OPTIONS) LSAN_OPTIONS=$(LSAN_TEST_OPTIONS) UBSAN_OPTIONS=print_stacktrace=1 ctest --output-on-failure -j $(JOBS) \
	  $(if $(ASAN_CTEST_EXCLUDE),-E '$(ASAN_CTEST_EXCLUDE)')
