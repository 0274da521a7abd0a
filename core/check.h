// check.h — programmer-error checks that stay on in release builds.
#pragma once
#include <cstdio>
#include <cstdlib>

#define BL_CHECK(cond)                                                                \
  do {                                                                                \
    if (!(cond)) {                                                                    \
      std::fprintf(stderr, "%s:%d: check failed: %s\n", __FILE__, __LINE__, #cond); \
      std::abort();                                                                   \
    }                                                                                 \
  } while (0)
