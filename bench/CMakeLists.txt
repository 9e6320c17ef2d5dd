# Benchmarks: grainwave-bench (whole-run engine timings) is defined here with the engine.
