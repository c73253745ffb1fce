#!/usr/bin/env bash
# relight-world-vs-bench.sh [BUILD_DIR] [ROUNDS]: the done-when figure of issue 6 in one run.
# Alternates `aclight bench --json` (its aos_float_to_rgba8 layout: float normals in, RGBA8 out,
# what relight-world lights) with `aclight relight-world --synthetic builtin --t 0.5 --json`, and
# prints, per round, the bench's time for one whole-world relight next to relight-world's first
# relight pass and its light tick (median of the passes after the first). docs/relight-world.md.
set -euo pipefail
build=${1:-build/release}; rounds=${2:-3}
cli="$build/tools/aclight/aclight"
[[ -x "$cli" ]] || { echo "relight-world-vs-bench: $cli not built (make release)" >&2; exit 2; }
for ((r = 1; r <= rounds; ++r)); do
  bench=$("$cli" bench --json --repeats 31)
  world=$("$cli" relight-world --synthetic builtin --t 0.5 --json)
  python3 - "$bench" "$world" <<'PY'
import json, sys
b, w = json.loads(sys.argv[1]), json.loads(sys.argv[2])
pred = b["layouts"]["aos_float_to_rgba8"]["ms"]
stage = {s["name"]: s for s in w["stages"]}
tick = w["relight_tick"]["median_seconds"] * 1e3
first = stage["relight"]["seconds"] * 1e3
stages = ", ".join("%s %.1f" % (n, s["seconds"] * 1e3) for n, s in stage.items())
print(f"bench predicts {pred:.3f} ms | relight-world tick {tick:.3f} ms ({tick / pred:.2f}x), "
      f"first pass {first:.3f} ms | whole command stages {w['total']['seconds'] * 1e3:.1f} ms "
      f"({stages}) | "
      f"{w['vertices']} vertices, {w['threads']} threads")
PY
done
