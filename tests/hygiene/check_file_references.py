#!/usr/bin/python3
"""Fails when a comment or document names a repository file that does not exist.

Usage: check_file_references.py REPO_ROOT

Scans every tracked source, build and documentation file (.cpp, .hpp, .cmake, CMakeLists.txt,
.md, .yaml, .py) for path-like references that start at one of the repository's top-level
folders and end in a file extension ("dem/contact/contact_law.hpp", "docs/theory.md",
"tests/fuzz/README.md", "common/atomic_file.{hpp,cpp}", "common/hash.hpp/.cpp",
"tests/dem/test_*.cpp") and prints FILE:LINE: PATH for each that names no file of the tree
(the files git tracks: a new file counts once it is added). Exit status 1 if any does.

Not checked, because they are legitimately not files of the repository:
  - paths under folders that are not top-level folders of the repository: build outputs
    (build/release/..., generated at build time), results folders of runs (runs/...),
    temporary and user paths (/tmp/..., OLD/grainwave-bench);
  - a path that continues another one ("build/release/python/x.py", "/work/x/dem/y.hpp"): only
    the whole path says what it names;
  - the headers the build generates (GENERATED below);
  - paths with a placeholder ("<suite>", "$D", "{name}" (a brace group without a comma), "...").
"""

import fnmatch
import itertools
import re
import subprocess
import sys
from pathlib import Path

SCANNED_SUFFIXES = {".cpp", ".hpp", ".cmake", ".md", ".yaml", ".py"}
SCANNED_NAMES = {"CMakeLists.txt"}

# A top-level folder, then path segments, the last with an extension. Segments may hold a glob
# (*) or a brace list ({hpp,cpp}). Not preceded by a path character: "a/dem/x.hpp" is another path.
BRACE = r"\{[A-Za-z0-9_.,+-]+\}"
SEGMENT = r"[A-Za-z0-9_.*+-]*(?:" + BRACE + r"[A-Za-z0-9_.*+-]*)*"
EXTENSION = r"\.(?:[A-Za-z*]|" + BRACE + r")(?:[A-Za-z0-9_*]|" + BRACE + r")*"
NOT_AFTER = r"(?<![A-Za-z0-9_./$<>{}~-])"
# Files the build writes into build/<preset>/generated/include, named by the sources that include
# them (the law table's code, cmake/GrainwaveLaws.cmake).
GENERATED = {"dem/law_table.hpp"}
PLACEHOLDER = re.compile(r"<|>|\$|\.\.\.|…|\{[^{},]*\}")


def tracked_files(root):
    """The files git tracks; outside a git checkout (a source archive), every file but builds."""
    try:
        out = subprocess.run(["git", "-C", str(root), "ls-files", "-z"], check=True,
                             capture_output=True).stdout
        return [p for p in out.decode().split("\0") if p]
    except (OSError, subprocess.CalledProcessError):
        return [str(p.relative_to(root)) for p in root.rglob("*")
                if p.is_file() and not p.relative_to(root).parts[0].startswith((".", "build"))]


def expand(path):
    """common/atomic_file.{hpp,cpp} and common/atomic_file.hpp/.cpp -> common/atomic_file.hpp,
    common/atomic_file.cpp"""
    pair = re.fullmatch(r"(.*)(\.[A-Za-z0-9_]+)/(\.[A-Za-z0-9_]+)", path)
    if pair:
        return [pair[1] + pair[2], pair[1] + pair[3]]
    parts = re.split(r"\{([^{}]*)\}", path)
    choices = [[p] if i % 2 == 0 else p.split(",") for i, p in enumerate(parts)]
    return ["".join(c) for c in itertools.product(*choices)]


def exists(path, files, folders):
    if "*" in path:
        return any(fnmatch.fnmatchcase(f, path) for f in files)
    return path in files or path in folders


def main():
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    root = Path(sys.argv[1]).resolve()
    files = tracked_files(root)
    # Tracked files that a change deleted but did not yet commit are gone for the check too.
    files = [f for f in files if (root / f).is_file()]
    file_set = set(files)
    folders = {str(Path(f).parent) for f in files}
    tops = sorted({f.split("/")[0] for f in files if "/" in f and not f.startswith(".")})
    pattern = re.compile(NOT_AFTER + "(?P<path>(?:" + "|".join(map(re.escape, tops)) + ")/(?:" +
                         SEGMENT + "/)*" + SEGMENT + EXTENSION + ")")

    stale = []
    for name in files:
        p = Path(name)
        if p.suffix not in SCANNED_SUFFIXES and p.name not in SCANNED_NAMES:
            continue
        try:
            text = (root / name).read_text(encoding="utf-8")
        except UnicodeDecodeError:
            continue
        for number, line in enumerate(text.splitlines(), start=1):
            for m in pattern.finditer(line):
                ref = m.group("path").rstrip(".")
                if PLACEHOLDER.search(ref):
                    continue
                for path in expand(ref):
                    if path not in GENERATED and not exists(path, file_set, folders):
                        stale.append(f"{name}:{number}: {path}")
    for s in stale:
        print(s)
    if stale:
        print(f"{len(stale)} reference(s) to files that do not exist", file=sys.stderr)
        return 1
    print(f"file references: {len(files)} tracked files, every named file exists")
    return 0


if __name__ == "__main__":
    sys.exit(main())
