#pragma once
// Which kernels the engine's passes run, for the layers above it: the choice is made per
// Simulation (Simulation::set_kernel_isa), defaulted from the environment. The kernels
// themselves are private to the engine (dem/simd/batch_kernels.hpp).
#include <cstdint>

namespace grainwave::dem {

// The instruction sets the passes are compiled for: the scalar pass of every build, and the lane
// kits' vector passes (dem/contact/lanes.hpp), whatever the build's -march (checked at run time).
// The pair and wall passes of Hertz–Mindlin and Li–Fjær run on both vector kits, the particles'
// gather and leapfrog on AVX-512 only; every one gives the scalar code's results bit for bit.
enum class KernelIsa : std::uint8_t { scalar, avx2, avx512 };

// "scalar", "avx2", "avx512"
const char* kernel_isa_name(KernelIsa isa);
// This CPU runs it (the scalar pass always; AVX-512: F, DQ, VL and BW).
bool kernel_isa_supported(KernelIsa isa);
// The widest this CPU runs.
KernelIsa best_kernel_isa();
// This CPU runs the AVX-512 kernels.
bool batch_kernels_supported();

// The environment's choice for new Simulations: GRAINWAVE_PAIR_KERNELS=vector (the default, also
// when unset: the widest this CPU runs), scalar, avx2 or avx512 — e.g. scalar to reproduce on an
// AVX-512 machine, bit for bit, a run made on a machine without it. It switches every kernel
// (pairs, walls, particles), not only the pairs'. Any other value, or a kit this CPU lacks:
// std::invalid_argument naming the variable and the allowed values.
KernelIsa kernel_isa_from_environment();
// What a Simulation created now runs its pair contacts with, for provenance: kernel_isa_name of
// the environment's choice (a law without a lane pass takes the scalar pass whatever it says).
const char* pair_kernels_in_use();

}  // namespace grainwave::dem
