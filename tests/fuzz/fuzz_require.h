// fuzz_require.h — a broken invariant in a fuzz target: say which, then trap, so that libFuzzer
// saves the input as a crash (fuzz-artifacts/crash-*).
#pragma once
#include <cstdio>

inline void fuzzRequire(bool ok, const char* target, const char* what) {
  if (ok) return;
  std::fprintf(stderr, "%s: %s\n", target, what);
  __builtin_trap();
}
