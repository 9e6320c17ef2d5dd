# The laboratory around the engine: specimen genesis, stress paths with servo-controlled plates,
# wave probes, strain gauges and fields, lattices, the relaxed elastic stiffness, ParaView output.
# Built on the engine's public API (dem/engine, dem/contact, dem/laws; never dem/simd).
grainwave_module(NAME lab LIBS grainwave::dem)
