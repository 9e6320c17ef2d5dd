#!/usr/bin/python3
"""No source file over 800 lines and no function over 150, outside tests (issue 23).

Usage: check_sizes.py REPO_ROOT. Functions are found by Universal Ctags (its JSON output with
start and end lines). The functions still over the limit are listed in ALLOWED with their
length today: the check fails when one grows, and when one has come under the limit (its entry
must then go), so the list can only shrink.
"""
import json
import subprocess
import sys
from pathlib import Path

MAX_FILE_LINES = 800
MAX_FUNCTION_LINES = 150
# (path, function): the length it may not exceed, and why it is still long.
ALLOWED = {}  # none left (issue 23: the last two went with the lane passes)


def tracked_sources(root):
    out = subprocess.run(["git", "-C", str(root), "ls-files", "*.cpp", "*.hpp"],
                         capture_output=True, text=True, check=True).stdout.split()
    return [p for p in out if not p.startswith("tests/")]


def functions(root, files):
    out = subprocess.run(["ctags", "--c++-kinds=f", "--fields=+ne", "--output-format=json",
                          "-f", "-"] + files, cwd=root, capture_output=True, text=True,
                         check=True).stdout
    for line in out.splitlines():
        tag = json.loads(line)
        if tag.get("kind") == "function" and "end" in tag:
            yield tag["path"], tag["name"], tag["line"], tag["end"] - tag["line"] + 1


def main():
    root = Path(sys.argv[1])
    files = tracked_sources(root)
    problems = []
    for f in files:
        n = sum(1 for _ in open(root / f, encoding="utf-8"))
        if n > MAX_FILE_LINES:
            problems.append(f"{f}: {n} lines (at most {MAX_FILE_LINES})")
    seen = set()
    for path, name, line, length in functions(root, files):
        if length <= MAX_FUNCTION_LINES:
            continue
        allowed = ALLOWED.get((path, name))
        if allowed is None:
            problems.append(f"{path}:{line}: {name} is {length} lines (at most "
                            f"{MAX_FUNCTION_LINES})")
        elif length > allowed[0]:
            problems.append(f"{path}:{line}: {name} grew to {length} lines (allowed {allowed[0]} "
                            f"until: {allowed[1]})")
        seen.add((path, name))
    for key in ALLOWED:
        if key not in seen:
            problems.append(f"{key[0]}: {key[1]} is no longer over {MAX_FUNCTION_LINES} lines: "
                            "remove its entry from ALLOWED")
    for p in problems:
        print(p)
    print(f"sizes: {len(files)} files, {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
