#!/usr/bin/python3
"""Fails when a place the law table generates names a contact law itself.

Usage: check_law_registration.py REPO_ROOT

The law variants, the contact-pass instantiations, the case-file parser, `grainwave params` and
the allowed-name messages come from the law table (dem/laws/laws.cmake), so adding a law is its
file and one table line (README "Adding a contact law"). This check reads the table and fails,
printing FILE:LINE: NAME, if any of those places spells a law's type or its registry name.
"""

import re
import sys
from pathlib import Path

# The places generated from the table, which must stay law-agnostic.
GENERATED_FROM_TABLE = [
    "dem/contact/law_registry.hpp",      # the variants, law_by_name, law_names
    "dem/engine/simulation_kernels.hpp",  # the contact-pass instantiation macros
    "dem/engine/simulation_step.cpp",     # their extern declarations
    "verification/law_parameters.hpp",    # the parameter reader of law: / wall_law:
    "app/params.cpp",                     # grainwave params
    "verification/energy_balance_case.cpp",  # an allowed-name message
]


def table_laws(root):
    """(type, header) of every grainwave_law(...) line of the table."""
    text = (root / "dem/laws/laws.cmake").read_text()
    return re.findall(r"^grainwave_law\((\w+)\s+([\w.]+)", text, re.M)


def registry_name(root, header):
    m = re.search(r'kName\s*=\s*"([^"]+)"', (root / "dem/laws" / header).read_text())
    return m.group(1) if m else None


def main(argv):
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    root = Path(argv[1])
    laws = table_laws(root)
    if len(laws) < 2:
        print("check_law_registration: the table lists fewer than two laws")
        return 1
    words = []
    for law_type, header in laws:
        words.append(re.escape(law_type))
        name = registry_name(root, header)
        if name is None:
            print(f"dem/laws/{header}: no kName")
            return 1
        words.append('"' + re.escape(name) + '"')
    pattern = re.compile(r"\b(" + "|".join(words) + r")")
    found = 0
    for path in GENERATED_FROM_TABLE:
        for number, line in enumerate((root / path).read_text().splitlines(), 1):
            code = line.split("//")[0]
            for m in pattern.finditer(code):
                print(f"{path}:{number}: {m.group(1)}")
                found += 1
    print(f"check_law_registration: {len(laws)} laws, {len(GENERATED_FROM_TABLE)} files, "
          f"{found} law names where the table should speak")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
