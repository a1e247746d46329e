# ancat — the user's entry points. Each target installs missing Debian packages first
# (scripts/install-deps, idempotent), then configures and builds with the CMake presets.
#   make run [MAIN_OUT=results/main]  build Release and run the main job, the seed case: the whole
#               Gardermoen line, two pantographs at 220 km/h, 0-200 Hz settings (run.band = "200Hz"),
#               fast path (linearised, planar); then its figures and HTML report into MAIN_OUT
#   make test   build and run every test (Release), then the unit and verification tests under ASan+UBSan
#   make install [PREFIX=~/.local]  build Release and install the ancat command into PREFIX/bin
#   make fuzz [FUZZ_SECONDS=60] [HARNESS=name]  fuzz every reader (libFuzzer, clang) for FUZZ_SECONDS
#               each; failing inputs go to tests/fuzz/regressions/, which make test replays
#   make bench  build Release and run the micro benchmarks (one core)
#   make bench-runs [MODE=quick] [OLD=path/to/old/ancat]  whole-run benchmarks of `ancat run` (wall time,
#               real-time factor); with OLD, each case runs with both binaries, side by side

JOBS ?= $(shell nproc 2>/dev/null || echo 2)
ANCAT := build/release/apps/ancat/ancat
SKIP_ASAN ?= 0
PREFIX ?= $(HOME)/.local
MAIN_OUT ?= results/main

.PHONY: run test bench bench-runs deps release asan test-release test-asan clean install fuzz

deps:
	@scripts/install-deps

release: deps
	@cmake --preset release >/dev/null
	@cmake --build --preset release -j $(JOBS)

asan: deps
	@cmake --preset asan >/dev/null
	@cmake --build --preset asan -j $(JOBS)

run: release
	$(ANCAT) run examples/gardermoen-s25.toml --out $(MAIN_OUT) --set 'run.band="200Hz"' \
	  --set run.formulation=linearised --set run.planar=true
	$(ANCAT) plot $(MAIN_OUT)
	$(ANCAT) report $(MAIN_OUT)
	@echo "the seed case: $(MAIN_OUT)/summary.json, series.h5, figures/, report.html"
	@echo "ancat is $(ANCAT); 'make install' puts it on PATH as $(PREFIX)/bin/ancat"

install: release
	@cmake --install build/release --prefix "$(PREFIX)" >/dev/null
	@echo "installed $(PREFIX)/bin/ancat"
	@case ":$$PATH:" in *":$(PREFIX)/bin:"*) ;; *) echo "add it to PATH: export PATH=\"$(PREFIX)/bin:\$$PATH\"";; esac

test-release: release
	ctest --preset release -j $(JOBS)

test-asan: asan
	ctest --preset asan -j $(JOBS)

test: test-release
ifeq ($(SKIP_ASAN),0)
	@$(MAKE) --no-print-directory test-asan
endif

bench: release
	OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1 taskset -c 0 build/release/bench/ancat_bench --benchmark_counters_tabular=true

fuzz:
	@FUZZ_SECONDS=$(or $(FUZZ_SECONDS),60) HARNESS="$(HARNESS)" scripts/fuzz

bench-runs: release
	bench/run_cases.sh "$(MODE)" $(OLD)

clean:
	rm -rf build results
