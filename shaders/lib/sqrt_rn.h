// sqrt_rn.h — the correctly rounded float sqrt from the device's approximate one (shared
// C++/GLSL; the GLSL blSqrt of shared/bl_lang.h uses it, and tests/test_sqrt_rn.cpp checks the
// C++ compilation against std::sqrt on every float).
//
// No double (consumer GPUs run FP64 at 1/64 rate, and HLSL has no double sqrt), no fma (lavapipe
// computes it unfused), and no float arithmetic whose operands or result may be subnormal
// (NVIDIA flushes those to zero). Two corrections of the device's guess give the same bits:
// a fast one in float arithmetic (blSqrtFast) for x in [2^-79, 2^127) and a guess within about
// 1.5 ulps, and the integer one (blSqrtFromGuessInt) for everything else. blSqrtFromGuess is
// the first with the second as its fallback; BL_SQRT_MODE (shared/bl_lang.h's blSqrt) picks it
// (2, the default) or the integer one alone (1).
//
// Usage: blSqrtFromGuess(x, sqrt(blSqrtGuessInput(x))) == std::sqrt(x), bit for bit, for every
// x >= 0 (and NaN where std::sqrt is NaN) whenever the device sqrt is within
// BL_SQRT_GUESS_ULPS floats of the correctly rounded root.
//
// The integer correction (docs/DESIGN.md, "Correctly rounded sqrt"): for a positive normal x and
// a positive normal guess s, write s = S * 2^q with S its 24-bit integer significand and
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
// The fast path decides the same tests on the same N = X - S^2, in floats: with u = 2^q = ulp(s),
// x - s^2 = N u^2 and s*u = S u^2 (exact: u is a power of two).
//  1. Residual (blSqrtResidual). Veltkamp's split (c = 4097 s, sh = c - (c - s), sl = s - sh)
//     gives s = sh + sl with 12 and 11 significant bits, so sh*sh, sh*sl, 2*sh*sl, sl*sl are
//     exact, and Dekker's err = ((sh*sh - p) + 2*sh*sl) + sl*sl with p = fl(s*s) is exact with
//     p + err = s^2 (radix 2, any precision, no underflow or overflow; t + 2*sh*sl is Dekker's
//     second partial sum (t + sh*sl) + sl*sh, a float). x - p is exact (Sterbenz: s^2 =
//     x (1 +- 2^-18) for a guess within 8 ulps, so p/2 <= x <= 2p). So R = fl((x - p) - err) is
//     x - s^2 rounded once: exact where |N| < 2^24, which holds when s is the correctly rounded
//     root (|N| <= S + 1/4: the Boldo-Daumas remainder), but not always for a merely faithful s
//     (N up to 2S, odd). Nothing
//     below needs R exact: it is only compared with floats t, and rounding is monotone, so
//     R > t <=> N u^2 > t and R >= t <=> N u^2 >= t.
//  2. Range. Every intermediate is a multiple of u^2 (sl of u, sh of 2^12 u, x of u^2: X is an
//     integer), so a nonzero one is >= u^2 >= 2^-126 when s >= 2^-40, which x >= 2^-79 ensures
//     (sqrt(x) >= 2^-39.5, far more than 8 ulps above 2^-40); the largest, sh*sh, is below
//     2^127 (1 + 2^-10) for x < 2^127. So nothing is subnormal (NVIDIA's flushing changes
//     nothing) and nothing overflows, and the whole path is the same function of (x, s) scaled
//     by 4^j: testing every x in [1, 4) with every guess tests the whole range. The range test
//     is one unsigned compare on x's bits, which also sends 0, subnormals, inf, NaN and negative
//     x to the integer path.
//  3. Decision (as in the loop). Too small <=> N > S <=> R > s*u. Too large <=> N <= -A, where
//     a = s - down (u, or u/2 when s is a power of two; exact by Sterbenz) and A = S a/u <=>
//     R <= -s*a. The strict and non-strict compares are exact: no ties (above). Otherwise s is
//     the root.
//  4. One step, guarded. Too small: up = s + u is the root iff sqrt(x) < s + 3u/2 (the gap above
//     up is u or 2u), i.e. X < (S + 3/2)^2, i.e. N <= 3S + 2. over = fl(R - 2su) is exact for
//     R <= 4su (Sterbenz) and >= 2su beyond, so over <= su <=> R <= 3su, and then N <= 3S + 2
//     (R is within 2 u^2 of N u^2 below 2^26 u^2). Too large: down = s - a is the root iff
//     sqrt(x) > s - a - b/2 (b = the gap below down: a, or a/2 when down is a power of two),
//     i.e. N > -(2A + B) + (a + b/2)^2/u^2 with B = S b/u, and (a + b/2)^2/u^2 <= 9/4.
//     under = fl(fl(R + 2sa) + sb): R + 2sa is exact for R >= -4sa (Sterbenz) and <= -2sa
//     beyond (then under < 0), so under >= margin <=> R >= margin - 2sa - sb with margin =
//     s*u*2^-20 = (S/2^20) u^2 >= 8 u^2, and then N >= -(2A + B) + 6. Past either guard (s at
//     least about 1.5 ulps off) blSqrtFast returns 0 and the integer loop decides. A guess equal
//     to the root always passes; one float off fails only within about 1/S of the guard edge;
//     two or more floats off always fail.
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
// ends at its first or second check, and the fast path (one step) decides nearly all of them.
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

// The integer correction: the correctly rounded sqrt of x, given guess = the device's
// sqrt(blSqrtGuessInput(x)) (within BL_SQRT_GUESS_ULPS ulps), for every x. +-0 -> x, +inf and
// NaN -> x, negative -> a quiet NaN; none of these reads the guess.
BL_FN float blSqrtFromGuessInt(float x, float guess) {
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

// fl(x - s^2), rounded once, without fma, for x in [2^-79, 2^127) and s within
// BL_SQRT_GUESS_ULPS floats of its root (see the top of the file): exact where s is the
// correctly rounded root.
BL_FN float blSqrtResidual(float x, float s) {
  BL_PRECISE float c = 4097.0f * s;  // Veltkamp: s = sh + sl, 12 + 11 significant bits
  BL_PRECISE float sh = c - (c - s);
  BL_PRECISE float sl = s - sh;
  BL_PRECISE float p = s * s;  // Dekker: p + err = s^2 exactly
  BL_PRECISE float err = ((sh * sh - p) + 2.0f * sh * sl) + sl * sl;
  BL_PRECISE float r = (x - p) - err;  // x - p exact (Sterbenz), then one rounding
  return r;
}

// The fast path (see the top of the file): the correctly rounded sqrt of x from guess = the
// device's sqrt(x), or 0.0f where it does not decide (x outside [2^-79, 2^127), or the guess not
// within about 1.5 ulps of the root); never a wrong root for a guess within BL_SQRT_GUESS_ULPS.
BL_FN float blSqrtFast(float x, float s) {
  if (floatBitsToUint(x) - 0x18000000u >= 0x67000000u) return 0.0f;  // bits of 2^-79 .. 2^127
  BL_PRECISE float r = blSqrtResidual(x, s);  // R = fl(x - s^2) = fl(N u^2)
  uint sBits = floatBitsToUint(s);
  float up = uintBitsToFloat(sBits + 1u);  // the neighbours of s
  float down = uintBitsToFloat(sBits - 1u);
  BL_PRECISE float su = s * (up - s);  // s*u = S u^2, u = ulp(s) (up - s, s - down: Sterbenz)
  if (r > su) {                        // N > S: s too small
    BL_PRECISE float over = r - 2.0f * su;  // exact where it is <= su (R <= 4su)
    return over <= su ? up : 0.0f;          // R <= 3su: N <= 3S + 2, up is the root
  }
  BL_PRECISE float sa = s * (s - down);  // s*a, a = s - down: u, or u/2 at a power of two
  if (r > -sa) return s;                 // N > -A: s is the root
  BL_PRECISE float sb = s * (down - uintBitsToFloat(sBits - 2u));  // s*b, b = the gap below down
  BL_PRECISE float under = (r + 2.0f * sa) + sb;  // R + 2sa exact where it matters (R >= -4sa)
  BL_PRECISE float margin = su * 9.5367431640625e-7f;  // s*u*2^-20 = (S/2^20) u^2: 8..16 u^2
  return under >= margin ? down : 0.0f;  // N >= -(2A + B) + 6: down is the root
}

// The correctly rounded sqrt of x from guess = the device's sqrt(blSqrtGuessInput(x)), for every
// x: the fast path, and the integer correction where it does not decide (BL_SQRT_MODE 2, the
// default; the GLSL blSqrt of shared/bl_lang.h spells it so that the device computes the scaled
// guess only for the fallback).
BL_FN float blSqrtFromGuess(float x, float guess) {
  float fast = blSqrtFast(x, guess);
  if (fast > 0.0f) return fast;
  return blSqrtFromGuessInt(x, guess);
}

BL_END

#endif  // BL_SQRT_RN_H
