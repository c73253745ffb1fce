#!/usr/bin/env python3
"""check_exports.py LIBACLIGHT_SO: libaclight.so is built with hidden visibility, so its dynamic
symbol table holds the C API (aclight_*) and the C++ API marked ACLIGHT_API, and none of the
internal helpers (namespaces ending in `detail`, src/ classes). Also checks that every function
include/aclight/aclight.h declares and a few functions from each C++ surface are there, so an
export that goes missing fails here (docs/install.md)."""
import os
import re
import subprocess
import sys

lib = sys.argv[1]
out = subprocess.run(["nm", "-DC", "--defined-only", lib], check=True, capture_output=True,
                     text=True).stdout
functions = []
for line in out.splitlines():
    parts = line.split(" ", 2)
    if len(parts) == 3 and parts[1] == "T":
        functions.append(parts[2])

errors = []
for name in functions:
    if not (name.startswith("aclight_") or name.startswith("aclight::")):
        errors.append(f"exported function outside the API: {name}")
    elif "detail::" in name.split("(")[0]:
        errors.append(f"internal helper exported: {name}")

required = ["aclight_version", "aclight_bake_static_lights", "aclight::snapshot_at(",
            "aclight::decode_region(", "aclight::DatFile::open(", "aclight::decode_texture(",
            "aclight::decode_gfxobj(", "aclight::light_vertices("]
# Every C entry point of the header (ACLIGHT_API <type> aclight_name(...)).
header = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "include",
                      "aclight", "aclight.h")
with open(header, encoding="utf-8") as f:
    declared = re.findall(r"ACLIGHT_API\s[^;(]*?\b(aclight_\w+)\s*\(", f.read())
if len(declared) < 30:
    errors.append(f"only {len(declared)} C entry points found in {header}")
exported = set(functions)
for name in declared:
    if name not in exported:
        errors.append(f"missing export of the C API: {name}")

for want in required:
    if not any(f.startswith(want) for f in functions):
        errors.append(f"missing export: {want}")

if len(functions) > 600:
    errors.append(f"{len(functions)} exported functions: visibility is probably not hidden")
for e in errors:
    print(e)
print(f"check_exports: {len(functions)} exported functions, {len(errors)} problems")
sys.exit(1 if errors else 0)
