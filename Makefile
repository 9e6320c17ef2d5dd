# Thin wrapper over scripts/setup, the CMake presets and ctest. The two commands of the README:
#   make verify   setup, release build, the default verification run (writes runs/)
#   make test     setup, release build, every CI test (unit, regression, verification), the unit
#                 tests again on the scalar passes (GRAINWAVE_PAIR_KERNELS=scalar), then once
#                 more under AddressSanitizer + UBSan
JOBS ?= $(shell nproc)
# CI (CI=true in the environment) builds with -Werror.
WERROR := $(if $(CI),ON,OFF)
RESULTS ?= runs

.PHONY: all setup build build-asan verify test test-asan format format-check bench docs clean

all: build

setup:
	@scripts/setup

# Configure once per preset (re-running CMake is left to the build, which does it when needed);
# the generated build.ninja is the mark, so a configure that failed half-way runs again. Ninja,
# not Make: it schedules compiles across target boundaries, so both cores stay busy while the
# engine's largest files compile.
# A folder configured earlier with another generator (Unix Makefiles before) is reconfigured.
forget_other_generator = @if [ -f build/$(1)/CMakeCache.txt ] && \
  ! grep -q '^CMAKE_GENERATOR:INTERNAL=Ninja$$' build/$(1)/CMakeCache.txt; then \
  echo "build/$(1): configured for another generator; configuring again for Ninja"; \
  rm -rf build/$(1)/CMakeCache.txt build/$(1)/CMakeFiles; fi
build/release/build.ninja: | setup
	$(call forget_other_generator,release)
	cmake --preset release -DGRAINWAVE_WERROR=$(WERROR)
build/asan/build.ninja: | setup
	$(call forget_other_generator,asan)
	cmake --preset asan -DGRAINWAVE_WERROR=$(WERROR)
build/bench/build.ninja: | setup
	$(call forget_other_generator,bench)
	cmake --preset bench

# The build's Python module (python/, when pybind11 is installed) is made importable by Debian's
# /usr/bin/python3 (scripts/python-path: a grainwave.pth naming build/release/python).
build: setup build/release/build.ninja
	cmake --build --preset release -j $(JOBS)
	@scripts/python-path build/release

# Only what the sanitizer run needs: the unit-test executables (the unit-tests target).
build-asan: setup build/asan/build.ninja
	cmake --build --preset asan -j $(JOBS) --target unit-tests

# The default verification run: `grainwave verify SUITE` writes runs/SUITE/ (manifest.json,
# checks.json, one folder per case) and the report runs/SUITE/report/index.html + report.md.
# SUITE defaults to quick (the paper's default specimen with probes + the fast exact cases);
# `grainwave list` names them all. Then the report is opened in headless Chromium at 1 400 px
# and checked (verdict first, links, no overflow, no blank figure; its screenshot is left in
# report/screenshot-1400px.png), also when a check failed (exit 1), whose report matters most.
SUITE ?= quick
verify: build
	@status=0; build/release/grainwave verify $(SUITE) --out $(RESULTS)/$(SUITE) || status=$$?; \
	if [ $$status -le 1 ]; then /usr/bin/python3 tests/reports/scripts/check_report_in_browser.py \
	  $(RESULTS)/$(SUITE)/report || exit 1; fi; exit $$status

test: build
	ctest --preset release -j $(JOBS)
	ctest --preset release-scalar -j $(JOBS)
	$(MAKE) --no-print-directory test-asan

test-asan: build-asan
	ctest --preset asan -j $(JOBS)

format:
	git ls-files '*.cpp' '*.hpp' | xargs clang-format -i

format-check:
	@git ls-files '*.cpp' '*.hpp' | xargs clang-format --dry-run --Werror && echo "format: clean"

# The documents generated from the code (a test fails when a committed one is not what the code
# does): the case-file key reference, the stages.csv column dictionary and README's timings.
docs: build
	build/release/grainwave keys --out docs/case-keys.md
	build/release/grainwave columns --out docs/stages-columns.md
	scripts/readme-timings build/release/grainwave

bench: setup build/bench/build.ninja
	cmake --build --preset bench -j $(JOBS)

clean:
	rm -rf build
