#!/usr/bin/env python3
"""The module graph check (docs/architecture.md): every #include "..." of src/, include/ and
tools/ must follow the "Areas" and "Public headers" tables of docs/architecture.md.

Usage: check_module_graph.py REPO_ROOT
Prints each forbidden edge as `file:line: area A includes X (area B), not allowed` and exits 1
when there is any; exits 0 and prints a one-line summary otherwise.
"""
import fnmatch
import os
import re
import sys

INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')
SOURCE_SUFFIXES = ('.c', '.cc', '.cpp', '.h', '.hpp')


def table_rows(text, heading):
    """The data rows of the first Markdown table after `## heading`, as lists of cells."""
    at = text.find('\n## ' + heading + '\n')
    if at < 0:
        raise SystemExit('docs/architecture.md has no "## %s" section' % heading)
    rows = []
    started = False
    for line in text[at:].split('\n')[2:]:
        if line.startswith('|'):
            started = True
            cells = [c.strip() for c in line.strip().strip('|').split('|')]
            if all(set(c) <= set('-: ') for c in cells):
                continue  # the separator row
            rows.append(cells)
        elif started:
            break
    return rows[1:]  # without the header row


def load_rules(root):
    with open(os.path.join(root, 'docs', 'architecture.md'), encoding='utf-8') as f:
        text = f.read()
    allowed = {}
    for cells in table_rows(text, 'Areas'):
        area = cells[0]
        deps = [d.strip() for d in cells[-1].split(',') if d.strip()]
        allowed[area] = set(deps) | {area}
    for area, deps in allowed.items():
        unknown = deps - set(allowed)
        if unknown:
            raise SystemExit('docs/architecture.md: area %s may include unknown areas %s'
                             % (area, sorted(unknown)))
    headers = [(cells[0], cells[1]) for cells in table_rows(text, 'Public headers')]
    for pattern, area in headers:
        if area not in allowed:
            raise SystemExit('docs/architecture.md: header %s belongs to unknown area %s'
                             % (pattern, area))
    return allowed, headers


def header_area(name, headers):
    """The area owning public header `name`: an exact row first, then the longest pattern."""
    for pattern, area in headers:
        if pattern == name:
            return area
    matches = [(len(p), area) for p, area in headers if fnmatch.fnmatchcase(name, p)]
    return max(matches)[1] if matches else None


def sources(directory):
    for dirpath, dirnames, filenames in os.walk(directory):
        dirnames.sort()
        for name in sorted(filenames):
            if name.endswith(SOURCE_SUFFIXES):
                yield os.path.join(dirpath, name)


def includes(path):
    with open(path, encoding='utf-8', errors='replace') as f:
        for number, line in enumerate(f, 1):
            m = INCLUDE.match(line)
            if m:
                yield number, m.group(1)


def main():
    root = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else '.')
    allowed, headers = load_rules(root)
    src = os.path.join(root, 'src')
    areas_on_disk = sorted(d for d in os.listdir(src) if os.path.isdir(os.path.join(src, d)))
    problems = []
    for d in areas_on_disk:
        if d not in allowed:
            problems.append('src/%s: not an area of docs/architecture.md "Areas"' % d)

    def target_area(inc, own_area, own_dir):
        """(area, description) of an include, or (None, why) when it cannot be placed."""
        if inc.startswith('aclight/'):
            area = header_area(inc[len('aclight/'):], headers)
            if area is None:
                return None, 'public header %s is in no row of "Public headers"' % inc
            return area, inc
        first = inc.split('/', 1)[0]
        if '/' in inc and first in areas_on_disk:
            return first, inc
        if os.path.exists(os.path.join(own_dir, inc)):
            return own_area, inc  # a file beside the includer
        return None, 'include "%s" names no area' % inc

    edges = 0
    # src/<area>/...: private code.
    for area in areas_on_disk:
        if area not in allowed:
            continue
        for path in sources(os.path.join(src, area)):
            rel = os.path.relpath(path, root)
            for line, inc in includes(path):
                to, what = target_area(inc, area, os.path.dirname(path))
                edges += 1
                if to is None:
                    problems.append('%s:%d: %s' % (rel, line, what))
                elif to not in allowed[area]:
                    problems.append('%s:%d: area %s includes %s (area %s), not allowed'
                                    % (rel, line, area, what, to))
    # include/aclight/*: each header in its owner's area.
    public = os.path.join(root, 'include', 'aclight')
    for path in sources(public):
        rel = os.path.relpath(path, root)
        own = header_area(os.path.basename(path), headers)
        if own is None:
            problems.append('%s: public header in no row of "Public headers"' % rel)
            continue
        for line, inc in includes(path):
            to, what = target_area(inc, own, os.path.dirname(path))
            edges += 1
            if to is None:
                problems.append('%s:%d: %s' % (rel, line, what))
            elif to not in allowed[own]:
                problems.append('%s:%d: %s (area %s) includes %s (area %s), not allowed'
                                % (rel, line, os.path.basename(path), own, what, to))
    # tools/: the public API and the tool's own files only.
    tools = os.path.join(root, 'tools')
    if os.path.isdir(tools):
        for path in sources(tools):
            rel = os.path.relpath(path, root)
            for line, inc in includes(path):
                edges += 1
                if inc.startswith('aclight/'):
                    if header_area(inc[len('aclight/'):], headers) is None:
                        problems.append('%s:%d: public header %s is in no row of "Public headers"'
                                        % (rel, line, inc))
                elif not os.path.exists(os.path.join(os.path.dirname(path), inc)):
                    problems.append('%s:%d: the CLI includes "%s", not a public header'
                                    % (rel, line, inc))
    for p in problems:
        print(p)
    if problems:
        print('module graph: %d problem(s); the rules are docs/architecture.md' % len(problems))
        return 1
    print('module graph: %d includes in %d areas follow docs/architecture.md'
          % (edges, len(areas_on_disk)))
    return 0


if __name__ == '__main__':
    sys.exit(main())
