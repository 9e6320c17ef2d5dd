#!/usr/bin/python3
"""Fails when a file includes a header of a layer it may not use.

Usage: check_layers.py REPO_ROOT

The layers, bottom up (docs/ARCHITECTURE.md): common, results, dem, lab, analytic, signal,
verification, reports, app; python and bench sit beside app, tests above everything. The build
enforces the same rules through the include roots (cmake/GrainwaveTargets.cmake); this check
also covers what a link cannot tell apart:
  - the engine's private headers (its SIMD kernels, the contact pass, the step's kernels) are
    used by dem/ alone (and its tests);
  - no include climbs out of its folder with "../";
  - a quoted include names its layer ("dem/engine/simulation.hpp"), except a file beside the
    including one.
Prints FILE:LINE: INCLUDE: why, for each wrong-way include; exit status 1 if any.
"""

import re
import subprocess
import sys
from pathlib import Path

# What each folder may include besides itself ("dem" is the engine's public headers).
ALLOWED = {
    "common": set(),
    "results": {"common"},
    "dem": {"common"},
    "lab": {"common", "dem"},
    "analytic": {"common"},
    "signal": {"common"},
    "verification": {"common", "results", "dem", "lab", "analytic", "signal"},
    "reports": {"common", "results"},
    "app": {"common", "results", "dem", "lab", "analytic", "signal", "verification", "reports"},
    "python": {"common", "results", "dem", "lab", "analytic", "signal", "verification"},
    "bench": {"common", "dem", "lab", "tests"},
    "tests": None,  # every layer, private headers too
}
LAYERS = [name for name in ALLOWED if name != "tests"] + ["tests"]

# The engine's private headers: what its passes share among themselves, not its API.
PRIVATE_PREFIXES = ("dem/simd/",)
PRIVATE_FILES = {"dem/engine/simulation_kernels.hpp", "dem/contact/contact_pass.hpp"}

INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')


def tracked_sources(root):
    out = subprocess.run(["git", "-C", str(root), "ls-files", "-z", "*.cpp", "*.hpp"],
                         check=True, capture_output=True).stdout
    return [p for p in out.decode().split("\0") if p]


def problem(source, included, root):
    """Why `source` may not include `included`, or None."""
    layer = source.split("/")[0]
    if ".." in Path(included).parts:
        return "climbs out of its folder ('..'): name the layer instead"
    target = included.split("/")[0]
    if "/" not in included:
        beside = (root / source).parent / included
        return None if beside.exists() else "names no layer and no file beside it"
    if target not in LAYERS:
        return None  # a third-party header in quotes (none today) is not a layer
    allowed = ALLOWED.get(layer)
    if allowed is None or target == layer:
        private = included.startswith(PRIVATE_PREFIXES) or included in PRIVATE_FILES
        if private and layer not in ("dem", "tests"):
            return "an engine-private header: use the engine's public API"
        return None
    if target not in allowed:
        return f"{layer}/ may use only {', '.join(sorted(allowed)) or 'nothing else'}"
    if included.startswith(PRIVATE_PREFIXES) or included in PRIVATE_FILES:
        return "an engine-private header: use the engine's public API"
    return None


def main(argv):
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    root = Path(argv[1])
    found = 0
    files = tracked_sources(root)
    for source in files:
        if source.split("/")[0] not in ALLOWED:
            continue
        for number, line in enumerate((root / source).read_text().splitlines(), 1):
            m = INCLUDE.match(line)
            if not m:
                continue
            why = problem(source, m.group(1), root)
            if why:
                print(f"{source}:{number}: {m.group(1)}: {why}")
                found += 1
    print(f"check_layers: {len(files)} files, {found} wrong-way includes")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
