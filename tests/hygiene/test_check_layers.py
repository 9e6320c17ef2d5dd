#!/usr/bin/python3
"""The rules of check_layers.py on known includes: each wrong way refused, each right way let be."""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))
import check_layers  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
REFUSED = [
    ("reports/verdict.cpp", "dem/engine/simulation.hpp"),
    ("reports/verdict.cpp", "verification/suite.hpp"),
    ("reports/verdict.cpp", "analytic/fits.hpp"),
    ("reports/verdict.cpp", "signal/travel_times.hpp"),
    ("dem/engine/simulation.cpp", "lab/genesis.hpp"),
    ("results/results_folder.cpp", "signal/trace_csv.hpp"),
    ("lab/probe.cpp", "dem/simd/batch_kernels.hpp"),
    ("lab/probe.cpp", "dem/engine/simulation_kernels.hpp"),
    ("verification/suite.cpp", "dem/simd/batch_kernels.hpp"),
    ("verification/suite.cpp", "reports/verdict.hpp"),
    ("verification/suite.cpp", "../dem/engine/simulation.hpp"),
    ("common/hash.cpp", "results/results_folder.hpp"),
    ("signal/pickers.cpp", "analytic/fits.hpp"),
]
ALLOWED = [
    ("reports/verdict.cpp", "results/results_folder.hpp"),
    ("reports/verdict.cpp", "common/nan.hpp"),
    ("lab/probe.cpp", "dem/engine/simulation.hpp"),
    ("dem/engine/simulation_step.cpp", "dem/simd/batch_kernels.hpp"),
    ("verification/suite.cpp", "dem/engine/kernel_choice.hpp"),
    ("app/verify.cpp", "reports/results_report.hpp"),
    ("tests/dem/test_batch_kernels.cpp", "dem/simd/batch_kernels.hpp"),
    ("tests/signal/test_pickers.cpp", "synthetic.hpp"),  # a file beside it
]

failures = 0
for source, included in REFUSED:
    if check_layers.problem(source, included, ROOT) is None:
        print(f"not refused: {source} including {included}")
        failures += 1
for source, included in ALLOWED:
    why = check_layers.problem(source, included, ROOT)
    if why is not None:
        print(f"refused: {source} including {included}: {why}")
        failures += 1
print(f"test_check_layers: {len(REFUSED) + len(ALLOWED)} cases, {failures} wrong")
sys.exit(1 if failures else 0)
