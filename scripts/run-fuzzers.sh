#!/usr/bin/env bash
# run-fuzzers.sh BUILD_DIR RUNS [JOBS]: runs each libFuzzer target in BUILD_DIR/fuzz for RUNS
# inputs, starting from its seed corpus in fuzz/corpus/<target>, JOBS targets at a time (default:
# the machine's cores). Fails when any target crashes or reports; its log tail is printed.
set -euo pipefail
build=$1; runs=$2; jobs=${3:-$(nproc)}
root=$(cd "$(dirname "$0")/.." && pwd)
shopt -s nullglob
targets=()
for t in "$build"/fuzz/fuzz_*; do [[ -x "$t" && -f "$t" ]] && targets+=("$t"); done
if [[ ${#targets[@]} -eq 0 ]]; then echo "run-fuzzers: no fuzz targets built"; exit 0; fi

# One target: its corpus copied to a scratch directory (libFuzzer adds to it), the log kept only
# on failure.
run_one() {
  local t=$1 runs=$2 root=$3 name work
  name=$(basename "$t")
  work=$(mktemp -d)
  [[ -d "$root/fuzz/corpus/$name" ]] && cp -r "$root/fuzz/corpus/$name"/. "$work"/
  if ! "$t" -runs="$runs" -max_len=65536 -timeout=10 -rss_limit_mb=2048 "$work" >"$work.log" 2>&1; then
    tail -n 60 "$work.log"; echo "fuzz: $name FAILED"; rm -rf "$work"; return 1
  fi
  echo "fuzz: $name ($runs runs) clean"
  rm -rf "$work" "$work.log"
}
export -f run_one
if printf '%s\n' "${targets[@]}" | xargs -P "$jobs" -I{} bash -c 'run_one "$@"' _ {} "$runs" "$root"; then
  echo "fuzz: all ${#targets[@]} targets ran clean"
else
  echo "fuzz: a target failed (its log is above)"; exit 1
fi
