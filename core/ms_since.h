// ms_since.h — milliseconds of steady_clock since t0 (the wall-clock figures of reports and
// command summaries; GPU work is timed by timestamps instead).
#pragma once
#include <chrono>

namespace bl {

inline double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace bl
