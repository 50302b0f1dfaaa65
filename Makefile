# drumdem: `make demo` installs what is missing, builds and runs a demo;
# `make test` builds and runs every test. See README.md.
BUILD    ?= build
SANITIZE ?= build-sanitize
JOBS     ?= $(shell nproc)
DEMO_OUT ?= out/demo

.PHONY: all deps build test demo sanitize sanitize-ci fuzz bench compare scale instructions analysis-validation clean

all: build

deps:
	@scripts/install-deps.sh

# WERROR=ON: every compiler warning is an error (CI).
WERROR   ?= OFF
# Tests the sanitizer build skips (a ctest -E regex; CI skips the slowest).
SANITIZE_EXCLUDE ?= ^$$

$(BUILD)/CMakeCache.txt:
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release -DDRUMDEM_WERROR=$(WERROR)

build: deps $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j $(JOBS)

# Tests run side by side, one OpenMP thread each unless a test asks for more
# (spinning threads of two processes on two cores would starve each other).
test: build
	OMP_NUM_THREADS=1 OMP_WAIT_POLICY=passive ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

demo: build
	@scripts/demo.sh $(BUILD)/drumdem $(DEMO_OUT)

sanitize: deps
	cmake -S . -B $(SANITIZE) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DDRUMDEM_SANITIZE=ON -DDRUMDEM_WERROR=$(WERROR)
	cmake --build $(SANITIZE) -j $(JOBS)
	DRUMDEM_SANITIZED=1 OMP_NUM_THREADS=1 OMP_WAIT_POLICY=passive ASAN_OPTIONS=detect_leaks=1 \
	  UBSAN_OPTIONS=print_stacktrace=1 ctest --test-dir $(SANITIZE) --output-on-failure -j $(JOBS) -E '$(SANITIZE_EXCLUDE)'

# CI's representative part of the sanitizer build (ASan + UBSan): the
# command, the physics, io, neighbour and scenario suites, the CLI tests of
# faults, kills, resume and bad input, and the fuzz replays.
SANITIZE_CI_TARGETS = drumdem drumdem_physics_tests drumdem_io_tests drumdem_neighbor_tests drumdem_scenario_tests \
  drumdem_fuzz_replay_scenario drumdem_fuzz_replay_checkpoint drumdem_fuzz_replay_run_directory
sanitize-ci: deps
	cmake -S . -B $(SANITIZE) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DDRUMDEM_SANITIZE=ON -DDRUMDEM_WERROR=$(WERROR)
	cmake --build $(SANITIZE) -j $(JOBS) --target $(SANITIZE_CI_TARGETS)
	set -e; for t in physics io neighbor scenario; do \
	  OMP_NUM_THREADS=1 ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 $(SANITIZE)/tests/drumdem_$${t}_tests; done
	DRUMDEM_SANITIZED=1 OMP_NUM_THREADS=1 OMP_WAIT_POLICY=passive ASAN_OPTIONS=detect_leaks=1 \
	  UBSAN_OPTIONS=print_stacktrace=1 ctest --test-dir $(SANITIZE) --output-on-failure -j $(JOBS) \
	  -R '^(fuzz\.replay_|cli\.(bad_scenarios|faults|kill_anywhere|resume_after_sigkill|run_directory)$$)'

# libFuzzer targets (clang, ASan + UBSan), each run FUZZ_SECONDS (docs/reliability.md).
FUZZ_SECONDS ?= 60
FUZZ_RUNS ?=
fuzz:
	FUZZ_SECONDS=$(FUZZ_SECONDS) FUZZ_RUNS=$(FUZZ_RUNS) JOBS=$(JOBS) scripts/fuzz.sh

bench: build
	$(BUILD)/drumdem bench

# drumdem against Debian's LAMMPS on the settled cascading-3d slice, 1 and 2
# cores, three alternating rounds (bench/compare-lammps.sh; docs/performance.md).
compare: build
	DRUMDEM=$(BUILD)/drumdem bench/compare-lammps.sh

# Rate, memory and rebuild time of a long drum from 5e4 to 4e6 spheres (bench/scale.sh).
scale: build
	DRUMDEM=$(BUILD)/drumdem bench/scale.sh

# Instructions a particle-step of the step, by function and source line,
# counted by callgrind in an AVX2 build (bench/instructions.sh): a figure
# that does not move with the host, for comparing builds.
instructions: deps
	bench/instructions.sh

# `drumdem analyze` on the quick rolling drum (one revolution) and the three
# quick regime scenarios (docs/analysis.md, "Validation"); about 30 minutes.
analysis-validation: build
	scripts/analysis_validation.sh $(BUILD) out/validation

clean:
	rm -rf $(BUILD) $(SANITIZE) build-fuzz
