// test_sqrt_rn.cpp — the correctly rounded sqrt of shaders/lib/sqrt_rn.h (the GLSL blSqrt),
// compiled as C++ from the same source, against std::sqrt (IEEE, correctly rounded), for both
// corrections it offers (BL_SQRT_MODE 2: blSqrtFromGuess, the float fast path with the
// integer fallback; 1: blSqrtFromGuessInt, integers only): every one of the 2^32 floats with a
// guess perturbed per input, and the worst guesses it is specified for (BL_SQRT_GUESS_ULPS
// floats off either way) across the range, subnormals and binade boundaries included. The fast
// path alone: every x of [1, 4) with every guess (the path is scale-invariant over its range, so
// this covers it), its residual, how often it decides, and its range's two ends with subnormals
// flushed to zero as NVIDIA does.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <mutex>
#include <random>
#include <thread>
#include <vector>
#if defined(__SSE2__) || defined(_M_X64)
#include <xmmintrin.h>  // _mm_getcsr / _mm_setcsr: flush-to-zero and denormals-are-zero
#define BL_TEST_HAVE_MXCSR 1
#endif

#include "shaders/shared/bl_lang.h"

namespace bl {
namespace {

using glsl::blSqrtFast;
using glsl::blSqrtFromGuess;
using glsl::blSqrtFromGuessInt;
using glsl::blSqrtGuessInput;
using glsl::blSqrtResidual;

uint32_t bits(float v) {
  return std::bit_cast<uint32_t>(v);
}
float fromBits(uint32_t b) {
  return std::bit_cast<float>(b);
}

// The device's sqrt as blSqrt calls it (of blSqrtGuessInput(x)), moved by `ulps` floats (bit
// patterns; the guess of every positive finite x is a positive normal float, far from 0 and
// infinity in bits, so the step never leaves the positive normals).
float guessOff(float x, int ulps) {
  return fromBits(bits(std::sqrt(blSqrtGuessInput(x))) + uint32_t(ulps));
}

// Both corrections of blSqrtFromGuess(x, guess) must equal std::sqrt(x) bit for bit; NaN for
// NaN.
bool same(float want, float got) {
  if (std::isnan(want)) return std::isnan(got);
  return bits(got) == bits(want);
}
bool agrees(float x, float guess) {
  const float want = std::sqrt(x);
  return same(want, blSqrtFromGuess(x, guess)) && same(want, blSqrtFromGuessInt(x, guess));
}

struct Mismatch {
  uint32_t x;
  int ulps;
};

unsigned threadCount() {
  return std::max(1u, std::thread::hardware_concurrency());
}

// Calls check(first, last, out) over [begin, end) in chunks on threadCount() threads; out
// collects the failures (at most a few per thread are kept).
template <class Check>
std::vector<Mismatch> overFloats(uint64_t begin, uint64_t end, Check check) {
  constexpr uint64_t kChunk = uint64_t(1) << 20;
  std::atomic<uint64_t> next{begin};
  std::mutex mutex;
  std::vector<Mismatch> failures;
  auto worker = [&] {
    std::vector<Mismatch> mine;
    for (uint64_t first; (first = next.fetch_add(kChunk)) < end;)
      check(uint32_t(first), uint32_t(std::min(first + kChunk, end) - 1), mine);
    std::lock_guard<std::mutex> lock(mutex);
    failures.insert(failures.end(), mine.begin(), mine.end());
  };
  std::vector<std::thread> threads(threadCount());
  for (std::thread& t : threads) t = std::thread(worker);
  for (std::thread& t : threads) t.join();
  return failures;
}
template <class Check>
std::vector<Mismatch> overAllFloats(Check check) {
  return overFloats(0, uint64_t(1) << 32, check);
}

void report(const std::vector<Mismatch>& failures) {
  for (size_t i = 0; i < std::min<size_t>(failures.size(), 10); ++i) {
    const float x = fromBits(failures[i].x);
    const float guess = guessOff(x, failures[i].ulps);
    ADD_FAILURE() << "x = " << x << " (0x" << std::hex << failures[i].x << std::dec
                  << "), guess off by " << failures[i].ulps << " ulps: fast path + fallback 0x"
                  << std::hex << bits(blSqrtFromGuess(x, guess)) << ", integers 0x"
                  << bits(blSqrtFromGuessInt(x, guess)) << ", want 0x" << bits(std::sqrt(x));
  }
  EXPECT_EQ(failures.size(), 0u);
}

// Every float, with a guess off by -3..3 ulps chosen by a hash of its bits (0 on 2 in 8).
TEST(SqrtRn, EveryFloatWithAPerturbedGuess) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<Mismatch> failures =
      overAllFloats([](uint32_t first, uint32_t last, std::vector<Mismatch>& out) {
        for (uint32_t b = first;; ++b) {
          const int ulps = int(((b * 2654435761u) >> 29) % 7u) - 3;
          const float x = fromBits(b);
          if (!agrees(x, guessOff(x, ulps)) && out.size() < 16) out.push_back({b, ulps});
          if (b == last) break;
        }
      });
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("2^32 floats, both corrections, on %u threads: %.1f s\n", threadCount(), s);
  report(failures);
}

// The guesses at the bound, -N..N floats off, on a few million inputs: random floats across the
// whole range, random subnormals, and every power of two (4^k and 2 * 4^k: the binade
// boundaries of x and of the root) with the 64 floats either side of it.
TEST(SqrtRn, GuessesAtTheErrorBound) {
  std::vector<uint32_t> inputs;
  std::mt19937 rng(20261212);
  for (int i = 0; i < 1000000; ++i) inputs.push_back(uint32_t(rng()) & 0x7fffffffu);
  for (int i = 0; i < 200000; ++i) inputs.push_back(uint32_t(rng()) & 0x007fffffu);
  for (uint32_t p = 1; p < 0x7f800000u; p = p < 0x00800000u ? p * 2 : p + 0x00800000u)
    for (uint32_t d = 0; d <= 128; ++d) inputs.push_back(p - 64 + d);
  for (uint32_t b : {0x00000001u, 0x007fffffu, 0x00800000u, 0x00800001u, 0x7f7fffffu, 0x3f800000u,
                     0x3f7fffffu, 0x40800000u, 0x407fffffu})
    inputs.push_back(b);
  constexpr int kN = BL_SQRT_GUESS_ULPS;
  std::vector<Mismatch> failures;
  uint64_t checked = 0;
  for (uint32_t b : inputs) {
    if (b == 0 || b >= 0x7f800000u) continue;  // p - 64 around 1: wrapped; +inf and NaN
    const float x = fromBits(b);
    for (int ulps = -kN; ulps <= kN; ++ulps, ++checked)
      if (!agrees(x, guessOff(x, ulps)) && failures.size() < 16) failures.push_back({b, ulps});
  }
  EXPECT_GT(checked, 20000000u);
  report(failures);
}

TEST(SqrtRn, SpecialValuesDoNotReadTheGuess) {
  for (float (*correct)(float, float) : {&blSqrtFromGuess, &blSqrtFromGuessInt}) {
    for (float guess : {0.0f, 1.0f, NAN, INFINITY}) {
      EXPECT_EQ(bits(correct(0.0f, guess)), bits(0.0f));
      EXPECT_EQ(bits(correct(-0.0f, guess)), bits(-0.0f));
      EXPECT_EQ(correct(INFINITY, guess), INFINITY);
      EXPECT_TRUE(std::isnan(correct(NAN, guess)));
      EXPECT_TRUE(std::isnan(correct(-1.0f, guess)));
      EXPECT_TRUE(std::isnan(correct(-INFINITY, guess)));
      EXPECT_TRUE(std::isnan(correct(-fromBits(1), guess)));  // negative subnormal
    }
  }
  for (float x : {0.0f, -0.0f, INFINITY, NAN, -1.0f, -INFINITY, fromBits(1), 0x1p-80f, 0x1p127f})
    EXPECT_EQ(bits(blSqrtFast(x, 1.0f)), 0u) << x;  // outside the fast path's range
}

TEST(SqrtRn, SubnormalsReachTheDeviceScaledToNormals) {
  for (uint32_t b : {1u, 2u, 3u, 0x1234u, 0x00400000u, 0x007fffffu}) {
    const float scaled = blSqrtGuessInput(fromBits(b));
    EXPECT_TRUE(std::isnormal(scaled)) << b;
    EXPECT_EQ(scaled, std::ldexp(fromBits(b), 64)) << b;
  }
  for (float x : {0.0f, -0.0f, 1.0f, 0x1p-126f, -fromBits(1), INFINITY})
    EXPECT_EQ(bits(blSqrtGuessInput(x)), bits(x));
}

// The fast path's range, [2^-79, 2^127), in bits.
constexpr uint32_t kFastFirst = 0x18000000u, kFastEnd = 0x7f000000u;

// Every x of [1, 4) (every significand, both exponent parities) with every guess -N..N floats
// off: where the fast path decides, it gives std::sqrt's bits. Its arithmetic is the same up to
// a power of 4 for every x of [2^-79, 2^127) (nothing subnormal, nothing overflows: see the top
// of sqrt_rn.h), so this covers the whole range. It decides every exact guess, nearly every
// guess one float off, and none further off (the integer loop takes those).
TEST(SqrtRn, FastPathOnEveryFloatOfTwoBinades) {
  constexpr int kN = BL_SQRT_GUESS_ULPS;
  std::mutex mutex;
  uint64_t decided[2 * kN + 1] = {};
  const std::vector<Mismatch> failures = overFloats(
      0x3f800000u, 0x40800000u, [&](uint32_t first, uint32_t last, std::vector<Mismatch>& out) {
        uint64_t mine[2 * kN + 1] = {};
        for (uint32_t b = first;; ++b) {
          const float x = fromBits(b), want = std::sqrt(x);
          for (int ulps = -kN; ulps <= kN; ++ulps) {
            const float got = blSqrtFast(x, fromBits(bits(want) + uint32_t(ulps)));
            if (got == 0.0f) continue;
            ++mine[ulps + kN];
            if (bits(got) != bits(want) && out.size() < 16) out.push_back({b, ulps});
          }
          if (b == last) break;
        }
        std::lock_guard<std::mutex> lock(mutex);
        for (int i = 0; i <= 2 * kN; ++i) decided[i] += mine[i];
      });
  report(failures);
  constexpr uint64_t kInputs = 0x01000000u;  // 2^24
  for (int ulps = -kN; ulps <= kN; ++ulps) {
    std::printf("x in [1, 4), guess %+d floats off: fast path %llu, integer loop %llu\n", ulps,
                (unsigned long long)decided[ulps + kN],
                (unsigned long long)(kInputs - decided[ulps + kN]));
    if (ulps == 0)
      EXPECT_EQ(decided[ulps + kN], kInputs);
    else if (ulps == -1 || ulps == 1)
      EXPECT_GE(decided[ulps + kN], kInputs - kInputs / 1000);
    else
      EXPECT_EQ(decided[ulps + kN], 0u) << ulps;
  }
}

// How often each path is taken on a random sample of the fast path's range (guesses exact and
// one float off either way), and that blSqrtFromGuess is right there.
TEST(SqrtRn, FastPathShareOnARandomSample) {
  std::mt19937 rng(20261216);
  constexpr int kSamples = 1000000;
  uint64_t fast[3] = {};
  std::vector<Mismatch> failures;
  for (int i = 0; i < kSamples; ++i) {
    const uint32_t b = kFastFirst + uint32_t(rng()) % (kFastEnd - kFastFirst);
    const float x = fromBits(b);
    for (int ulps = -1; ulps <= 1; ++ulps) {
      const float guess = guessOff(x, ulps);
      if (blSqrtFast(x, guess) != 0.0f) ++fast[ulps + 1];
      if (!agrees(x, guess) && failures.size() < 16) failures.push_back({b, ulps});
    }
  }
  report(failures);
  for (int ulps = -1; ulps <= 1; ++ulps) {
    std::printf("random x in [2^-79, 2^127), guess %+d floats off: fast path %llu of %d\n", ulps,
                (unsigned long long)fast[ulps + 1], kSamples);
    EXPECT_GE(fast[ulps + 1], uint64_t(kSamples - kSamples / 1000)) << ulps;
  }
  EXPECT_EQ(fast[1], uint64_t(kSamples));
}

// blSqrtResidual is x - s^2 rounded once (computed exactly in double, then rounded), and exact
// for the correctly rounded s; for a guess a float or more off it may be inexact (the count is
// printed), which the fast path's comparisons do not need (sqrt_rn.h, step 1).
TEST(SqrtRn, ResidualIsXMinusSSquaredRoundedOnce) {
  constexpr int kN = BL_SQRT_GUESS_ULPS;
  std::mutex mutex;
  uint64_t inexact[2 * kN + 1] = {};
  const std::vector<Mismatch> failures = overFloats(
      0x3f800000u, 0x40800000u, [&](uint32_t first, uint32_t last, std::vector<Mismatch>& out) {
        uint64_t mine[2 * kN + 1] = {};
        for (uint32_t b = first;; ++b) {
          const float x = fromBits(b), root = std::sqrt(x);
          for (int ulps = -kN; ulps <= kN; ++ulps) {
            const float s = fromBits(bits(root) + uint32_t(ulps));
            const double exact = double(x) - double(s) * double(s);  // exact: 48-bit s^2
            const float r = blSqrtResidual(x, s);
            if (bits(r) != bits(float(exact)) && out.size() < 16) out.push_back({b, ulps});
            if (double(r) != exact) ++mine[ulps + kN];
          }
          if (b == last) break;
        }
        std::lock_guard<std::mutex> lock(mutex);
        for (int i = 0; i <= 2 * kN; ++i) inexact[i] += mine[i];
      });
  EXPECT_EQ(failures.size(), 0u);
  for (size_t i = 0; i < std::min<size_t>(failures.size(), 10); ++i)
    ADD_FAILURE() << "x = 0x" << std::hex << failures[i].x << ", s off by " << std::dec
                  << failures[i].ulps;
  EXPECT_EQ(inexact[kN], 0u);
  std::printf(
      "x in [1, 4): residual inexact for guesses -1, +1, -2, +2 floats off: %llu %llu "
      "%llu %llu of 2^24\n",
      (unsigned long long)inexact[kN - 1], (unsigned long long)inexact[kN + 1],
      (unsigned long long)inexact[kN - 2], (unsigned long long)inexact[kN + 2]);
}

#ifdef BL_TEST_HAVE_MXCSR
// Subnormals flushed to zero in float arithmetic, as NVIDIA does (x86 MXCSR FTZ and DAZ, set on
// each worker thread): at both ends of the fast path's range, nothing changes (every x of its
// lowest two and highest two binades, guesses 0, +-1, +-2 and +-N floats off). And the flush
// is in effect: just below the range the residual does go wrong.
TEST(SqrtRn, FastPathRangeEndsWithSubnormalsFlushed) {
  constexpr unsigned kFlush = 0x8040u;  // FTZ (bit 15) | DAZ (bit 6)
  auto flushed = [](auto check) {
    return [check](uint32_t first, uint32_t last, std::vector<Mismatch>& out) {
      const unsigned csr = _mm_getcsr();
      _mm_setcsr(csr | kFlush);
      check(first, last, out);
      _mm_setcsr(csr);
    };
  };
  auto exact = flushed([](uint32_t first, uint32_t last, std::vector<Mismatch>& out) {
    for (uint32_t b = first;; ++b) {
      const float x = fromBits(b), want = std::sqrt(x);  // x, want: normal, unaffected
      for (int ulps : {0, -1, 1, -2, 2, -BL_SQRT_GUESS_ULPS, BL_SQRT_GUESS_ULPS}) {
        const float guess = fromBits(bits(want) + uint32_t(ulps));
        if (bits(blSqrtFromGuess(x, guess)) != bits(want) && out.size() < 16)
          out.push_back({b, ulps});
      }
      if (b == last) break;
    }
  });
  report(overFloats(kFastFirst, kFastFirst + 0x01000000u, exact));
  report(overFloats(kFastEnd - 0x01000000u, kFastEnd, exact));
  std::atomic<uint64_t> wrong{0};
  overFloats(kFastFirst - 0x01000000u, kFastFirst,
             flushed([&](uint32_t first, uint32_t last, std::vector<Mismatch>&) {
               uint64_t mine = 0;
               for (uint32_t b = first;; ++b) {
                 const float x = fromBits(b), s = std::sqrt(x);
                 if (double(blSqrtResidual(x, s)) != double(x) - double(s) * double(s)) ++mine;
                 if (b == last) break;
               }
               wrong += mine;
             }));
  std::printf("x in [2^-81, 2^-79), subnormals flushed: residual wrong on %llu of 2^24\n",
              (unsigned long long)wrong.load());
  EXPECT_GT(wrong.load(), 0u);
}
#endif

}  // namespace
}  // namespace bl
