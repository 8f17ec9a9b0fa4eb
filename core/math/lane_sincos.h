#pragma once
/// VectorSinCos (math/vector_sincos.h) with its quadrant chosen by the bits of the rounded
/// quotient instead of by arithmetic, for the cart-pole's structure-of-arrays RK4, where sin
/// and cos are most of the work and the multiply ports are the bottleneck.
///
/// The reduction and the two polynomials are VectorSinCos's, operation for operation, so the
/// results are the same bit for bit (tests/core/math/lane_sincos_test.cpp), except that a zero
/// result may differ in its sign (VectorSinCos forms it as 0 * c + s). Valid for
/// |x| <= kVectorSinCosMaxArgument like VectorSinCos; NaN or infinite x gives NaN. Needs IEEE
/// round-to-nearest and no -ffast-math; no FMA contraction may change the order (it is the
/// reason callers compile it for AVX2 without FMA).

#include <bit>
#include <cstdint>

#include "math/vector_sincos.h"

namespace bps {

inline void LaneSinCos(double x, double& sin_x, double& cos_x) {
  using namespace sincos_constants;  // VectorSinCos's

  const double shifted = x * kTwoOverPi + kRoundMagic;
  const double q = shifted - kRoundMagic;
  const double r = ((x - q * kPio2First) - q * kPio2Second) - q * kPio2Third;
  const double z = r * r;
  const double sin_r = r + r * z * (kS1 + z * (kS2 + z * (kS3 + z * (kS4 + z * (kS5 + z * kS6)))));
  const double half_z = 0.5 * z;
  const double w = 1.0 - half_z;
  const double cos_r =
      w + (((1.0 - w) - half_z) +
           z * z * (kC1 + z * (kC2 + z * (kC3 + z * (kC4 + z * (kC5 + z * kC6))))));
  // shifted = 1.5 * 2^52 + q exactly, its unit in the last place 1: the low mantissa bits are
  // q + 2^51, so bit 0 is q mod 2 and bit 1 is floor(q / 2) mod 2 (negative q included).
  const std::uint64_t bits = std::bit_cast<std::uint64_t>(shifted);
  const std::uint64_t odd = bits & 1;
  const std::uint64_t second = (bits >> 1) & 1;
  // Quadrants 1 and 3 swap sin and cos; 2 and 3 negate sin, 1 and 2 negate cos: sign flips of
  // the sign bit, which are exact.
  const double sin_base = odd != 0 ? cos_r : sin_r;
  const double cos_base = odd != 0 ? sin_r : cos_r;
  sin_x = std::bit_cast<double>(std::bit_cast<std::uint64_t>(sin_base) ^ (second << 63));
  cos_x = std::bit_cast<double>(std::bit_cast<std::uint64_t>(cos_base) ^ ((second ^ odd) << 63));
}

}  // namespace bps
