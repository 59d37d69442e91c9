// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file VectorClones.h
 * @brief mocap_VectorClones before a function compiles its loops for AVX-512, AVX2 and the x86-64
 * baseline (SSE2), the dynamic loader picking the widest the CPU has. The core is built without
 * contraction (-ffp-contract=off) and every vectorized loop does element-wise IEEE operations
 * (no reassociation), so each clone computes the same bits; only the width of a step changes
 * (FeatureDigestTest holds them on whichever clone the machine runs).
 */
#ifndef mocap_VectorClones_h
#define mocap_VectorClones_h

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && !defined(__AVX2__)
#define mocap_VectorClones __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define mocap_VectorClones
#endif

#endif
