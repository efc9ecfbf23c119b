#pragma once
// Four-wide packs of doubles for straight-line vector code (the packed CRBA, tree factorisation,
// kinematics and RNEA in dynamics/, the belt quadrature in restraint/): GCC/clang generic vectors,
// one AVX register where the build has -mavx, two SSE2 registers otherwise. Each lane gets exactly
// the IEEE operation of the scalar expression it replaces (no FMA: the build has
// -ffp-contract=off), so packed code can be bit-for-bit its scalar original.
//
// A 3-vector or a 3 x 3 column rides in lanes 0..2; lane 3 repeats lane 2 and is never read (a
// 0.0 there makes GCC emit a register-to-register VEX vmovq that valgrind 3.19, which measures
// this code, cannot decode: SIGILL).
#include <cstring>

#include "math/types.hpp"

// In a build without -mavx GCC and clang warn that passing these packs by value would change the
// ABI (-Wpsabi). Every function taking them is inline and file-local to its user, so no ABI is
// involved. GCC emits the note when it generates code, at the end of the translation unit, so the
// setting is not popped: it stays off for the rest of the (unity) translation unit.
#if defined(__clang__)
#pragma clang diagnostic ignored "-Wpsabi"
#elif defined(__GNUC__)
#pragma GCC diagnostic ignored "-Wpsabi"
#endif

namespace seatsim::pack4 {

using Pack4 = double __attribute__((vector_size(32)));
using Pack2 = double __attribute__((vector_size(16)));

inline Pack4 broadcast(double a) { return Pack4{a, a, a, a}; }

// Loads and stores through memcpy: Eigen's fixed-size members are only 8- or 16-byte aligned.
template <typename P>
inline P load_pack(const double* p) {
  P v;
  std::memcpy(&v, p, sizeof(P));
  return v;
}
template <typename P>
inline void store_pack(double* p, const P& v) {
  std::memcpy(p, &v, sizeof(P));
}

// A 3-vector, or column c of a 3 x 3 matrix, in lanes 0..2 (lane 3 = lane 2).
inline Pack4 vec3_pack(const double* x) { return Pack4{x[0], x[1], x[2], x[2]}; }
inline Pack4 vec3_pack(const Vec3& a) { return vec3_pack(a.data()); }
inline Pack4 column_pack(const Mat3& a, int c) { return vec3_pack(&a(0, c)); }
// Lanes 0..2 into three consecutive doubles.
inline void store3(double* out, const Pack4& x) {
  out[0] = x[0];
  out[1] = x[1];
  out[2] = x[2];
}
inline Vec3 to_vec3(const Pack4& x) { return Vec3(x[0], x[1], x[2]); }

}  // namespace seatsim::pack4
