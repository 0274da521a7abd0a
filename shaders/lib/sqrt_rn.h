// sqrt_rn.h — the correctly rounded float sqrt from the device's approximate one, with 32-bit
// integer arithmetic only (shared C++/GLSL; the GLSL blSqrt of shared/bl_lang.h uses it, and
// tests/test_sqrt_rn.cpp checks the C++ compilation against std::sqrt on every float).
//
// No double (consumer GPUs run FP64 at 1/64 rate, and HLSL has no double sqrt), no fma (lavapipe
// computes it unfused), and no float arithmetic whose operands or result may be subnormal
// (NVIDIA flushes those to zero): the only float operation is the device sqrt of a normal
// number, made by the caller; everything else is integer work on the bits.
//
// Usage: blSqrtFromGuess(x, sqrt(blSqrtGuessInput(x))) == std::sqrt(x), bit for bit, for every
// x >= 0 (and NaN where std::sqrt is NaN) whenever the device sqrt is within
// BL_SQRT_GUESS_ULPS floats of the correctly rounded root.
//
// The argument (docs/DESIGN.md, "Correctly rounded sqrt"): for a positive normal x and a
// positive normal guess s, write s = S * 2^q with S its 24-bit integer significand and
// x = X * 2^(2q). Then X = Mx * 2^k with Mx x's 24-bit significand and k = ex + 150 - 2 es (the
// biased exponents of x and s); k is in 21..26 for any s within a factor 2 of sqrt(x), so X is
// an integer. s is the correctly rounded root iff sqrt(X) lies strictly between the midpoints
// to its neighbours:
//   s too small  <=>  X >= (S + 1/2)^2 = S^2 + S + 1/4  <=>  X - S^2 > S,
//   s too large  <=>  X <= (S - 1/2)^2 = S^2 - S + 1/4  <=>  X - S^2 <= -S,
// (X is an integer, so X never equals a midpoint's square: sqrt has no ties), except that for
// S = 2^23 (s a power of two) the lower neighbour is half an ulp away: too large <=>
// X <= (S - 1/4)^2  <=>  X - S^2 <= -S/2. Each step moves s one ulp (its bits +-1, which also
// crosses binades correctly) and recomputes S, q and k.
// X - S^2 is computed modulo 2^32 (uint multiply and shift wrap in both languages) and read as
// a signed int: exact while |X - S^2| < 2^31. Every s the loop visits lies between the guess
// and the result, within N = BL_SQRT_GUESS_ULPS ulps of it, so |S - sqrt(X)| <= 2N + 1 (ulps of
// an upper binade are 2^(q+1)) and |X - S^2| <= (2N + 1) * (2^25 + 2N + 1) < 2^30 for N = 8
// (the modular form is exact up to N = 30).
//
// shared/bl_lang.h includes this file after its language prelude (which this code needs) and
// before its blSqrt; the include below comes before the guard, so including this file first
// also works.
#include "../shared/bl_lang.h"
#ifndef BL_SQRT_RN_H
#define BL_SQRT_RN_H

// How far the guess may be from the correctly rounded root, in floats (ulps): the loop makes at
// most this many one-ulp steps. A device sqrt within N - 1/2 ulps of the exact root qualifies.
// Vulkan's bound for sqrt is "inherited from 1.0 / inversesqrt()" (inversesqrt 2 ulp, division
// 2.5 ulp): about 4 ulp from inversesqrt's relative error, plus 2.5, so 8. D3D's tolerance was
// not checked here. An H100's sqrt was measured 1 ulp off on 14% of inputs, so the loop there
// ends at its first or second check.
#define BL_SQRT_GUESS_ULPS 8

BL_BEGIN

// The bits of x * 2^64 for a positive subnormal x (bits 1..0x7fffff), built from the bits: the
// significand normalized by its highest set bit, the exponent 64 larger. The result is a normal
// float in [2^-85, 2^-63).
BL_FN uint blSqrtScaledSubnormalBits(uint bits) {
  uint shift = uint(23 - findMSB(bits));  // 1..23: moves the highest set bit to bit 23
  return ((64u - shift) << 23) + (bits << shift);  // + (bits << shift) adds the hidden bit
}

// The value whose device sqrt is blSqrtFromGuess's guess: x itself, except that a positive
// subnormal x becomes x * 2^64 (exactly; its root is then 2^32 times x's, also exactly), so the
// device never sees a subnormal (which NVIDIA would flush to zero).
BL_FN float blSqrtGuessInput(float x) {
  uint bits = floatBitsToUint(x);
  if (bits - 1u < 0x007fffffu) return uintBitsToFloat(blSqrtScaledSubnormalBits(bits));
  return x;
}

// The correctly rounded sqrt of x, given guess = the device's sqrt(blSqrtGuessInput(x)) (within
// BL_SQRT_GUESS_ULPS ulps). +-0 -> x, +inf and NaN -> x, negative -> a quiet NaN; none of these
// reads the guess.
BL_FN float blSqrtFromGuess(float x, float guess) {
  uint xBits = floatBitsToUint(x);
  if ((xBits & 0x7fffffffu) == 0u) return x;                      // +-0 (compared as bits:
  if (xBits >= 0x80000000u) return uintBitsToFloat(0x7fc00000u);  // a flushing == 0 would take
  if (xBits >= 0x7f800000u) return x;                             // subnormals for zero)
  uint unscale = 0u;  // exponent bits to take off the result: 32 (2^-32) for a subnormal x
  if (xBits < 0x00800000u) {
    xBits = blSqrtScaledSubnormalBits(xBits);
    unscale = 32u << 23;
  }
  uint xExp = xBits >> 23;                          // 1..254
  uint xSig = (xBits & 0x007fffffu) | 0x00800000u;  // Mx: 2^23..2^24-1
  uint s = floatBitsToUint(guess);
  for (int step = 0; step < BL_SQRT_GUESS_ULPS; ++step) {
    uint sSig = (s & 0x007fffffu) | 0x00800000u;  // S
    uint k = xExp + 150u - 2u * (s >> 23);        // X = Mx * 2^k, k in 21..26
    int d = int((xSig << k) - sSig * sSig);       // X - S^2, exact (see the top of the file)
    int below = int(sSig == 0x00800000u ? sSig >> 1 : sSig);  // S/2 at a power of two, else S
    if (d > int(sSig)) {
      s += 1u;  // sqrt(X) >= S + 1/2
    } else if (d <= -below) {
      s -= 1u;  // sqrt(X) <= the midpoint to the lower neighbour
    } else {
      break;  // s is the correctly rounded root
    }
  }
  return uintBitsToFloat(s - unscale);
}

BL_END

#endif  // BL_SQRT_RN_H
