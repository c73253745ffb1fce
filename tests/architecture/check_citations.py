#!/usr/bin/env python3
"""The citation check (docs/README.md "Citations"): the repository's docs, comments and data cite
the retail function (e.g. `SkyDesc::GetLighting`) or the repository's own docs (docs/...), never a
file a reader of the repository does not have: the project's design contract and spec files.

Usage: check_citations.py REPO_ROOT
Prints each offending line as `file:line: cites NAME, which is not in the repository` and exits 1
when there is any; exits 0 with a one-line summary otherwise.
"""
import os
import re
import sys

# The out-of-repository files (and their section-sign citations) that must not be cited.
FORBIDDEN = re.compile(
    r"retail-behaviour|ac-formats|ac-assets|retail-terrain-texture(?:\.md|\s+[0-9§])"
    r"|DESIGN\.md|\bspec\s*§|\bspec/[\w-]+\.md")
ROOTS = ["README.md", "CMakeLists.txt", "Makefile", "docs", "include", "src", "tools", "shaders",
         "bindings", "data", "scripts", "web", "tests", "fuzz", "bench", "cmake"]
SKIP_DIRS = {".git", "build", "images", "corpus", "__pycache__"}
SELF = os.path.abspath(__file__)


def files(root):
    for top in ROOTS:
        path = os.path.join(root, top)
        if os.path.isfile(path):
            yield path
            continue
        for dirpath, dirnames, filenames in os.walk(path):
            dirnames[:] = [d for d in dirnames if d not in SKIP_DIRS]
            for name in filenames:
                yield os.path.join(dirpath, name)


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else "."
    problems = 0
    checked = 0
    for path in files(root):
        if os.path.abspath(path) == SELF:
            continue
        try:
            with open(path, encoding="utf-8") as f:
                text = f.read()
        except (UnicodeDecodeError, OSError):
            continue  # binary data (PNG, dat)
        checked += 1
        for number, line in enumerate(text.split("\n"), 1):
            for m in FORBIDDEN.finditer(line):
                print("%s:%d: cites %s, which is not in the repository (cite the retail function "
                      "or docs/...)" % (os.path.relpath(path, root), number, m.group(0)))
                problems += 1
    print("check_citations: %d files, %d problems" % (checked, problems))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
