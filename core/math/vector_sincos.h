#pragma once
/// sin and cos together, written without branches or library calls so that a loop over many
/// arguments vectorises (the particle filter steps 100 cart-poles at once; glibc's sin and cos
/// are scalar calls that the compiler cannot vectorise without -ffast-math).
///
/// Method (fdlibm's, in double precision throughout): x = q pi/2 + r with q the nearest integer
/// to 2x/pi and r in [-pi/4, pi/4] by a three-part Cody-Waite reduction, the fdlibm minimax
/// polynomials for sin r and cos r, and the quadrant q mod 4 chosen by exact products with 0 and 1. Accurate to a
/// few ulp for |x| <= kVectorSinCosMaxArgument (tests/core/math/vector_sincos_test.cpp checks
/// it against std::sin and std::cos); a NaN or infinite x gives NaN. Needs IEEE round-to-
/// nearest and no -ffast-math (which would fold the rounding trick away).

namespace bps {

/// Beyond this |x| the reduction loses accuracy (q * pi/2's first part must stay exact); callers
/// fall back to std::sin / std::cos.
inline constexpr double kVectorSinCosMaxArgument = 1.0e5;

/// The constants of the reduction and the polynomials (fdlibm's), shared with LaneSinCos
/// (math/lane_sincos.h) so the two stay the same operation for operation.
namespace sincos_constants {

inline constexpr double kTwoOverPi = 6.36619772367581382433e-01;
inline constexpr double kRoundMagic = 6755399441055744.0;  // 1.5 * 2^52: adding it rounds to integer
// pi/2 = kPio2First + kPio2Second + kPio2Third; the first two have 33 significant bits, so
// q * them is exact for |q| < 2^20.
inline constexpr double kPio2First = 1.57079632673412561417e+00;
inline constexpr double kPio2Second = 6.07710050630396597660e-11;
inline constexpr double kPio2Third = 2.02226624879595063154e-21;
inline constexpr double kS1 = -1.66666666666666324348e-01, kS2 = 8.33333333332248946124e-03,
                        kS3 = -1.98412698298579493134e-04, kS4 = 2.75573137070700676789e-06,
                        kS5 = -2.50507602534068634195e-08, kS6 = 1.58969099521155010221e-10;
inline constexpr double kC1 = 4.16666666666666019037e-02, kC2 = -1.38888888888741095749e-03,
                        kC3 = 2.48015872894767294178e-05, kC4 = -2.75573143513906633035e-07,
                        kC5 = 2.08757232129817482790e-09, kC6 = -1.13596475577881948265e-11;

}  // namespace sincos_constants

inline void VectorSinCos(double x, double& sin_x, double& cos_x) {
  using namespace sincos_constants;
  const double q = (x * kTwoOverPi + kRoundMagic) - kRoundMagic;
  const double r = ((x - q * kPio2First) - q * kPio2Second) - q * kPio2Third;
  const double z = r * r;
  const double sin_r = r + r * z * (kS1 + z * (kS2 + z * (kS3 + z * (kS4 + z * (kS5 + z * kS6)))));
  // cos r = 1 - z/2 + z^2 C(z), summed as fdlibm does to keep the last bit.
  const double half_z = 0.5 * z;
  const double w = 1.0 - half_z;
  const double cos_r =
      w + (((1.0 - w) - half_z) +
           z * z * (kC1 + z * (kC2 + z * (kC3 + z * (kC4 + z * (kC5 + z * kC6))))));
  // Quadrant bits of q, in doubles so that the selects vectorise with the rest:
  // floor(q / 2) = round(q / 2 - 1/4) for integer q.
  const double half_q = (q * 0.5 - 0.25 + kRoundMagic) - kRoundMagic;
  const double odd = q - 2.0 * half_q;                                     // q mod 2
  const double second_bit = half_q - 2.0 * ((half_q * 0.5 - 0.25 + kRoundMagic) - kRoundMagic);
  // Selects as products with 0 and 1, which are exact and, unlike ?:, always vectorise.
  const double sign = 1.0 - 2.0 * second_bit;  // -1 for quadrants 2 and 3
  const double even = 1.0 - odd;
  sin_x = sign * (odd * cos_r + even * sin_r);
  cos_x = sign * (even * cos_r - odd * sin_r);
}

}  // namespace bps
