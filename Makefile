# agility — two commands for a new user: `make demo` and `make test`.
# Both run `make setup` first, which is idempotent and fast when nothing changed.
SHELL := /bin/bash
.DEFAULT_GOAL := help
PYTHON ?= python3
VENV := .venv
STAMPS := .stamps
WS := ros2_ws
WS_INPUTS := $(shell find $(WS)/src \( -name package.xml -o -name setup.py -o -name setup.cfg \
	-o -name CMakeLists.txt -o -name '*.msg' -o -name '*.yaml' -o -path '*/resource/*' \) -type f)
PYTEST_ARGS ?=
# make test: two pytest-xdist workers, a module's tests on one (its fixtures built once);
# XDIST= runs them in one process
XDIST ?= -n 2 --dist loadscope

.PHONY: help setup demo test test-fast lint bench clean

help:  ## list the targets
	@grep -E '^[a-z-]+:.*## ' $(MAKEFILE_LIST) | sed 's/:.*## /\t/'

setup: $(STAMPS)/workspace  ## create .venv, install pinned wheels, build the ROS 2 workspace

$(STAMPS)/venv: requirements.txt tools/fix_cmake_paths.py
	@mkdir -p $(STAMPS)
	@$(PYTHON) -c 'import sys; sys.exit(0 if sys.version_info[:2] == (3, 11) else \
		"agility: the ROS 2 Jazzy wheels need Python 3.11; set PYTHON=python3.11")'
	test -x $(VENV)/bin/python || $(PYTHON) -m venv $(VENV)
	@# pip's index config here names local mirrors that may be absent: drop that noise only
	$(VENV)/bin/python -m pip install --quiet --disable-pip-version-check -r requirements.txt \
		2> >(grep -v "^WARNING: Location '.*' is ignored" >&2)
	$(VENV)/bin/python tools/fix_cmake_paths.py
	@touch $@

$(STAMPS)/workspace: $(STAMPS)/venv $(WS_INPUTS)
	@command -v cmake >/dev/null || { echo "agility: installing cmake (Debian)"; \
		(apt-get update -qq && apt-get install -y -qq cmake) >/dev/null; }
	cd $(WS) && PATH="$(CURDIR)/$(VENV)/bin:$$PATH" \
		CMAKE_PREFIX_PATH="$(CURDIR)/$(VENV)" AMENT_PREFIX_PATH="$(CURDIR)/$(VENV)" \
		$(CURDIR)/$(VENV)/bin/colcon --log-level error build --symlink-install \
		--event-handlers console_direct- status- \
		--cmake-args -DPython3_EXECUTABLE=$(CURDIR)/$(VENV)/bin/python -DBUILD_TESTING=OFF
	@# compile the core's kernels into their on-disk cache once, here, not in every command
	tools/env.sh python -m agility_sim.warmup
	@touch $@

demo: setup  ## fly the standard card on the F-99A and print the metrics
	./agility demo

test: setup  ## run the whole test suite (graph, CLI and study runs included)
	tools/env.sh python -m pytest -q $(XDIST) $(PYTEST_ARGS) tests

test-fast: setup  ## the fast subset (no node graph, no slow runs): under a minute
	tools/env.sh python -m pytest -q -m "not slow and not graph" $(PYTEST_ARGS) tests

lint: setup  ## ruff over the sources
	$(VENV)/bin/ruff check ros2_ws/src tests benchmarks tools

bench: setup  ## run the benchmarks (not tests)
	tools/env.sh python benchmarks/bench_core.py

clean:  ## remove the venv, the build and the stamps
	rm -rf $(VENV) $(STAMPS) $(WS)/build $(WS)/install $(WS)/log
