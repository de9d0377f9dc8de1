# The README's commands. Each sets up what it needs on a fresh Debian 12 machine:
# apt packages (installed when run as root, otherwise the exact apt line is printed),
# a .venv with the Python dependencies, and the build (one CMake tree, driven by
# scikit-build-core, shared by the Python package, the example binary and ctest).

PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
BUILD_DIR := build/cmake
APT_PACKAGES := g++ make libeigen3-dev liborocos-kdl-dev liburdfdom-dev libgtest-dev libnlopt-cxx-dev
JOBS ?= 2

.PHONY: all system-deps venv install build bench-build test ctest pytest sanitize demo reproduce readme-results bench stubs clean

all: build

# Debian packages: checked with dpkg-query (a removed package whose config files remain counts as
# missing), installed only when missing. Debian's own python3 also needs python3-dev (headers)
# and python3-venv (ensurepip), and a minimal Debian has no python3 at all; another Python
# needs its headers.
system-deps:
	@missing=""; \
	packages="$(APT_PACKAGES)"; \
	py="$$(command -v $(PYTHON) || true)"; \
	if [ -z "$$py" ]; then \
	  if [ "$(PYTHON)" != python3 ]; then echo "PYTHON=$(PYTHON): no such command" >&2; exit 1; fi; \
	  packages="$$packages python3 python3-dev python3-venv"; \
	else \
	  case "$$(readlink -f "$$py")" in /usr/bin/*) packages="$$packages python3-dev python3-venv";; esac; \
	fi; \
	for p in $$packages; do \
	  [ "$$(dpkg-query -W -f='$${db:Status-Status}' $$p 2>/dev/null)" = installed ] || missing="$$missing $$p"; \
	done; \
	if [ -n "$$py" ] && ! $(PYTHON) -c 'import sysconfig, os, sys; sys.exit(not os.path.exists(os.path.join(sysconfig.get_paths()["include"], "Python.h")))' 2>/dev/null; then \
	  case " $$missing " in *" python3-dev "*) ;; *) \
	    echo "$(PYTHON) has no development headers (Python.h); install them or set PYTHON=" >&2; exit 1;; \
	  esac; \
	fi; \
	if [ -n "$$missing" ]; then \
	  if [ "$$(id -u)" = 0 ]; then \
	    echo "installing:$$missing"; \
	    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends $$missing; \
	  else \
	    echo "missing Debian packages; run:"; \
	    echo "  sudo apt-get install -y --no-install-recommends$$missing"; exit 1; \
	  fi; \
	fi

# A .venv whose interpreter or pip no longer works (its Python was removed or upgraded, or an
# earlier `python3 -m venv` failed half-way for want of python3-venv) is made again from scratch.
ifneq ($(wildcard $(VENV)/.stamp),)
ifneq ($(shell $(PY) -c "import pip" >/dev/null 2>&1 && echo ok),ok)
$(info $(VENV) is broken: making it again)
$(shell rm -f $(VENV)/.stamp)
endif
endif

# The virtual environment with the build tools and every runtime, test and bench dependency;
# redone when pyproject.toml (or this file's list of tools) changes.
$(VENV)/.stamp: pyproject.toml Makefile | system-deps
	$(PY) -c "import pip" >/dev/null 2>&1 || { rm -rf $(VENV) && $(PYTHON) -m venv $(VENV); }
	$(PY) -m pip install -q --upgrade pip
	$(PY) -m pip install -q "scikit-build-core>=0.10" "pybind11>=3.0" "cmake>=3.18" ninja
	$(MAKE) --no-print-directory install PIP_INSTALL_ARGS='.[test,bench,stats]'
	touch $@

venv: system-deps $(VENV)/.stamp

# Builds and installs the package into .venv. The persistent build dir keeps it incremental and
# holds the example binary and the GoogleTest suite for ctest; the C++ benchmark binaries are
# built only for the benchmarks (BENCHMARKS=ON, `make bench-build`), which keeps them out of the
# set-up time of `make test`.
PIP_INSTALL_ARGS ?= --no-deps .
BENCHMARKS ?= OFF
install:
	CMAKE_BUILD_PARALLEL_LEVEL=$(JOBS) $(PY) -m pip install -q --no-build-isolation \
	  -C build-dir=$(BUILD_DIR) -C cmake.define.TIMEJERK_BUILD_TESTS=ON \
	  -C cmake.define.TIMEJERK_BUILD_BENCHMARKS=$(BENCHMARKS) $(PIP_INSTALL_ARGS)

build: venv
	$(MAKE) --no-print-directory install

bench-build: venv
	$(MAKE) --no-print-directory install BENCHMARKS=ON

ctest: build
	$(VENV)/bin/ctest --test-dir $(BUILD_DIR) --output-on-failure -j$(JOBS)

# The suite's files run on $(JOBS) workers (pytest-xdist); every test writes under its own tmp_path.
pytest: build
	$(PY) -m pytest -q -n $(JOBS)

test: ctest pytest

# The core and the GoogleTest suite built with AddressSanitizer and UndefinedBehaviorSanitizer in
# their own tree (the Python module is not: it would need a sanitized interpreter), then ctest
# there. Any report fails the run (halt_on_error, no recovery from UB, leak checks on; the only
# suppression is urdfdom's own leak, tests/cpp/lsan.supp). Eigen uses its own aligned malloc under
# ASan unless told that malloc aligns already, and KDL (built without ASan) then frees what our
# inlined Eigen code allocated the other way: EIGEN_MALLOC_ALREADY_ALIGNED=1 keeps both alike
# (UBSan's alignment check verifies the assumption).
SANITIZE_DIR := build/sanitize
SANITIZE_FLAGS := -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
SANITIZE_CXXFLAGS := $(SANITIZE_FLAGS) -DEIGEN_MALLOC_ALREADY_ALIGNED=1
sanitize: venv
	PATH="$(abspath $(VENV))/bin:$$PATH" cmake -S . -B $(SANITIZE_DIR) -G Ninja \
	  -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g1" \
	  -DCMAKE_CXX_FLAGS="$(SANITIZE_CXXFLAGS)" -DCMAKE_EXE_LINKER_FLAGS="$(SANITIZE_FLAGS)" \
	  -DTIMEJERK_BUILD_TESTS=ON -DTIMEJERK_BUILD_EXAMPLES=ON
	PATH="$(abspath $(VENV))/bin:$$PATH" cmake --build $(SANITIZE_DIR) -j$(JOBS)
	ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:halt_on_error=1 \
	LSAN_OPTIONS=suppressions=$(abspath tests/cpp/lsan.supp) \
	UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  $(VENV)/bin/ctest --test-dir $(SANITIZE_DIR) --output-on-failure -j$(JOBS)

# The README's main command: sets everything up like `make test`, then runs the paper's
# experiment with the default settings (Table II, Fig. 2-4, runs.json into results/; a few
# seconds). REPRODUCE_ARGS adds options, e.g. make reproduce REPRODUCE_ARGS="--runs 20".
REPRODUCE_ARGS ?=
reproduce: build
	$(VENV)/bin/timejerk reproduce --out results $(REPRODUCE_ARGS)
	@echo "beyond the paper: a dispensing bead with a certified tool-speed limit, a process speed and a tolerance"
	$(VENV)/bin/timejerk plan examples/tasks/ur5_dispensing.toml --out results/beyond \
	  --export json --tool-speed-figure --quiet

# The README's results: the 20-seed run, its figures and tables, committed under examples/results/.
readme-results: build
	$(VENV)/bin/timejerk reproduce --runs 20 --out build/readme --quiet
	mkdir -p examples/results
	cp build/readme/fig3_convergence.png build/readme/fig3_evaluations.png \
	  build/readme/fig4_joint2.png build/readme/fig_path3d.png \
	  build/readme/stats.md build/readme/table2.md examples/results/
	$(PY) examples/splice_figure.py

demo: build
	$(BUILD_DIR)/timejerk_example
	$(PY) examples/kinematics_demo.py

bench: bench-build
	$(PY) benchmarks/run_all.py

# Regenerates python/timejerk/_core.pyi from the built module (a test checks it is current).
stubs: build
	$(PY) tests/python/core_stub.py --write

clean:
	rm -rf build results $(VENV)
