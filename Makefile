# The two commands a newcomer needs: `make demo` and `make test`. Both install what is missing
# (Debian packages only, scripts/install-deps.sh), configure with CMake presets and build.
JOBS ?= $(shell nproc)
FUZZ_RUNS ?= 20000
# WERROR=ON turns compiler warnings into errors in the release build (gcc; CI: .ci/run). The
# clang sanitizer build shows its warnings without failing on them.
WERROR ?= OFF

.PHONY: demo test deps release asan fuzz fuzz-run bench clean format

deps:
	@bash scripts/install-deps.sh

release: deps
	@cmake --preset release -DACLIGHT_WERROR=$(WERROR) >/dev/null
	@cmake --build --preset release -j $(JOBS)

asan: deps
	@cmake --preset asan >/dev/null
	@cmake --build --preset asan -j $(JOBS)

fuzz: deps
	@cmake --preset fuzz >/dev/null
	@cmake --build --preset fuzz -j $(JOBS)

# Runs every fuzz target for a fixed number of runs over its seed corpus. The targets come from
# the asan tree (clang, ASan + UBSan, coverage-instrumented), which `make test` builds anyway: one
# sanitizer build of the library instead of two.
fuzz-run: asan
	@bash scripts/run-fuzzers.sh build/asan $(FUZZ_RUNS)

demo: release
	./build/release/tools/aclight/aclight demo

test: release asan
	ctest --preset release
	ctest --preset asan
	@$(MAKE) --no-print-directory fuzz-run

bench: release
	./build/release/tools/aclight/aclight bench --json

format:
	@git ls-files '*.cpp' '*.hpp' '*.h' | xargs clang-format -i

clean:
	rm -rf build out
