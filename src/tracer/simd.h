#pragma once
// P3DS_SIMD_CLONES in front of a function with a hot 16-lane loop compiles it three times —
// for AVX-512, AVX2 and the x86-64 baseline the project is built for — and picks one when the
// program loads (GCC function multi-versioning through an ifunc). The loops are written in
// structure-of-arrays form (tracer/packet.h, camera.h, sampler.cpp) so that each version vectorises at its
// own width. The tracer is compiled with -ffp-contract=off (src/tracer/CMakeLists.txt), so no clone fuses
// multiply-adds and all round identically: an image does not depend on the CPU.
// Elsewhere (clang, other CPUs) the macro is empty and the baseline code is used.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && defined(__ELF__)
#define P3DS_SIMD_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define P3DS_SIMD_CLONES
#endif

namespace p3ds::tracer {

// Rays per packet: the trip count of every packet loop (16 floats: one AVX-512 register).
inline constexpr int kPacket = 16;

}  // namespace p3ds::tracer
