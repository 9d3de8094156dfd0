# groove: two commands on a fresh Debian 12 machine (as root, or with sudo):
#   make test   install what is missing, build, run the whole test suite through CTest
#   make demo   install, build, run the main scenario with every component as its own process
# Other targets: build, bench, clean. BUILD_DIR and JOBS can be overridden.

BUILD_DIR ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=
SUDO := $(shell [ "$$(id -u)" -eq 0 ] || echo sudo)
# ccache hits across clones in different folders (CI builds a fresh clone).
export CCACHE_BASEDIR := $(CURDIR)

.PHONY: all deps configure build test demo bench clean

all: build

deps:
	@$(SUDO) deploy/install-deps.sh

configure: deps
	@cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release -DGROOVE_WERROR=ON $(CMAKE_FLAGS) > $(BUILD_DIR).configure.log 2>&1 \
	  || { cat $(BUILD_DIR).configure.log; exit 1; }
	@echo "configured $(BUILD_DIR) (log: $(BUILD_DIR).configure.log)"

build: configure
	@cmake --build $(BUILD_DIR) -j $(JOBS)

test: build
	@cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS)

demo: build
	@deploy/demo.sh $(BUILD_DIR) $(ARGS)

bench: build
	@cmake --build $(BUILD_DIR) --target bench

clean:
	rm -rf $(BUILD_DIR) $(BUILD_DIR).configure.log
