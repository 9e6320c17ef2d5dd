#pragma once
// Which kernels the engine's passes run, for the layers above it: the choice is made per
// Simulation (Simulation::set_vector_kernels), defaulted from the environment. The kernels
// themselves are private to the engine (dem/simd/batch_kernels.hpp).
namespace grainwave::dem {

// This CPU runs the AVX-512 kernels (F, DQ, VL, BW).
bool batch_kernels_supported();

// The environment's choice for new Simulations: GRAINWAVE_PAIR_KERNELS=vector (the default, also
// when unset) or scalar, e.g. to reproduce on an AVX-512 machine, bit for bit, a run made on a
// machine without it. It switches every kernel (pairs, walls, particles), not only the pairs'.
// Any other value: std::invalid_argument naming the variable and the allowed values.
bool vector_kernels_from_environment();
// What a Simulation created now runs its pair contacts with, for provenance: "avx512" or
// "scalar" (the law's own choice, li_fjaer_batch_applies(), aside).
const char* pair_kernels_in_use();

}  // namespace grainwave::dem
