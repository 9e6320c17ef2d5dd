#pragma once
// Lanes: the one notation the contact laws and the pass drivers are written in, so that each law
// exists once and runs as the scalar pass (one contact, `double`) and as the vector passes (four
// or eight contacts in AVX2 or AVX-512 registers), bit for bit the same.
//
// A lane kit is a namespace that defines
//   Lane                       a number per lane (double in the scalar kit)
//   Mask                       a truth value per lane (bool in the scalar kit)
//   kWidth                     lanes per Lane
//   splat(double) -> Lane;  + − × ÷ and unary −, correctly rounded (IEEE), never fused
//   sqrt, min, max (std::min/std::max's choice of operand, zero signs included), abs
//   < <= > >= == != -> Mask;  Mask & | and !;  any(Mask);  select(Mask, yes, no)
// and then includes dem/contact/lane_vec3.hpp (3-vectors of lanes) and the law and pass files
// written over them (dem/laws/*_lanes.hpp, dem/simd/*_pass.hpp), which have no include guard and
// include nothing: they are compiled once per kit, in the kit's namespace.
//
// Kits: grainwave::dem::lanes::scalar (dem/contact/lane_kit_scalar.hpp, the baseline code of every
// build), ::avx2 and ::avx512 (dem/simd/kit_avx2.hpp, dem/simd/kit_avx512.hpp, included only
// inside a `#pragma GCC target` region of the kernels' own files). Each kit's copy of the law is
// compiled for that kit's instruction set and has its own symbols, so no baseline function is
// ever compiled with instructions the CPU may lack (the way Highway's per-target namespaces do
// it; Highway itself is not used: see docs/ARCHITECTURE.md, "Lanes").
//
// Bitwise agreement needs the same operations in the same order in every kit: no reciprocal or
// root estimates, no fused multiply-add (-ffp-contract=off, cmake/GrainwaveTargets.cmake), and
// min/max that pick the operand std::min/std::max pick.
#include "dem/contact/lane_kit_scalar.hpp"
