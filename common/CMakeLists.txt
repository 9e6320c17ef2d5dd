# What every layer needs and nothing of the engine: the byte hash, the NaN constant, atomic
# result files, the byte writer and reader of saved states. No dependency.
grainwave_module(NAME common)
