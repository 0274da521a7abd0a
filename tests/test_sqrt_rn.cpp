// test_sqrt_rn.cpp — the correctly rounded sqrt of shaders/lib/sqrt_rn.h (the GLSL blSqrt),
// compiled as C++ from the same source, against std::sqrt (IEEE, correctly rounded): every one
// of the 2^32 floats with a guess perturbed per input, and the worst guesses it is specified
// for (BL_SQRT_GUESS_ULPS floats off either way) across the range, subnormals and binade
// boundaries included.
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

#include "shaders/shared/bl_lang.h"

namespace bl {
namespace {

using glsl::blSqrtFromGuess;
using glsl::blSqrtGuessInput;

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

// blSqrtFromGuess(x, guess) must equal std::sqrt(x) bit for bit; NaN for NaN.
bool agrees(float x, float guess) {
  const float want = std::sqrt(x), got = blSqrtFromGuess(x, guess);
  if (std::isnan(want)) return std::isnan(got);
  return bits(got) == bits(want);
}

struct Mismatch {
  uint32_t x;
  int ulps;
};

// Calls check(first, last, failures) over [0, 2^32) in chunks on hardware_concurrency()
// threads; returns the failures (at most a few per thread are kept).
template <class Check>
std::vector<Mismatch> overAllFloats(Check check) {
  constexpr uint64_t kTotal = uint64_t(1) << 32, kChunk = uint64_t(1) << 22;
  std::atomic<uint64_t> next{0};
  std::mutex mutex;
  std::vector<Mismatch> failures;
  auto worker = [&] {
    std::vector<Mismatch> mine;
    for (uint64_t first; (first = next.fetch_add(kChunk)) < kTotal;)
      check(uint32_t(first), uint32_t(first + kChunk - 1), mine);
    std::lock_guard<std::mutex> lock(mutex);
    failures.insert(failures.end(), mine.begin(), mine.end());
  };
  std::vector<std::thread> threads(std::max(1u, std::thread::hardware_concurrency()));
  for (std::thread& t : threads) t = std::thread(worker);
  for (std::thread& t : threads) t.join();
  return failures;
}

void report(const std::vector<Mismatch>& failures) {
  for (size_t i = 0; i < std::min<size_t>(failures.size(), 10); ++i) {
    const float x = fromBits(failures[i].x);
    ADD_FAILURE() << "x = " << x << " (0x" << std::hex << failures[i].x << std::dec
                  << "), guess off by " << failures[i].ulps << " ulps: got 0x" << std::hex
                  << bits(blSqrtFromGuess(x, guessOff(x, failures[i].ulps))) << ", want 0x"
                  << bits(std::sqrt(x));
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
  std::printf("2^32 floats on %u threads: %.1f s\n",
              std::max(1u, std::thread::hardware_concurrency()), s);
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
  for (float guess : {0.0f, 1.0f, NAN, INFINITY}) {
    EXPECT_EQ(bits(blSqrtFromGuess(0.0f, guess)), bits(0.0f));
    EXPECT_EQ(bits(blSqrtFromGuess(-0.0f, guess)), bits(-0.0f));
    EXPECT_EQ(blSqrtFromGuess(INFINITY, guess), INFINITY);
    EXPECT_TRUE(std::isnan(blSqrtFromGuess(NAN, guess)));
    EXPECT_TRUE(std::isnan(blSqrtFromGuess(-1.0f, guess)));
    EXPECT_TRUE(std::isnan(blSqrtFromGuess(-INFINITY, guess)));
    EXPECT_TRUE(std::isnan(blSqrtFromGuess(-fromBits(1), guess)));  // negative subnormal
  }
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

}  // namespace
}  // namespace bl
