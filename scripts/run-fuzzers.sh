#!/usr/bin/env bash
# run-fuzzers.sh BUILD_DIR RUNS: runs each libFuzzer target in BUILD_DIR/fuzz for RUNS inputs,
# starting from its seed corpus in fuzz/corpus/<target>. Fails on the first crash or sanitizer report.
set -euo pipefail
build=$1; runs=$2
root=$(cd "$(dirname "$0")/.." && pwd)
shopt -s nullglob
targets=("$build"/fuzz/fuzz_*)
if [[ ${#targets[@]} -eq 0 ]]; then echo "run-fuzzers: no fuzz targets built"; exit 0; fi
for t in "${targets[@]}"; do
  [[ -x "$t" && -f "$t" ]] || continue
  name=$(basename "$t")
  corpus="$root/fuzz/corpus/$name"
  work=$(mktemp -d)
  [[ -d "$corpus" ]] && cp -r "$corpus"/. "$work"/
  echo "fuzz: $name ($runs runs)"
  if ! "$t" -runs="$runs" -max_len=65536 -timeout=10 -rss_limit_mb=2048 "$work" >"$work.log" 2>&1; then
    tail -n 60 "$work.log"; echo "fuzz: $name FAILED"; exit 1
  fi
  rm -rf "$work" "$work.log"
done
echo "fuzz: all targets ran clean"
