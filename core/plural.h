// plural.h — "1 edit", "2 edits": counts in messages (the CLI, the backends' errors).
#pragma once
#include <string>

namespace bl {

// "<n> <noun>" with the noun's plural (`pluralNoun`, default noun + "s") unless n is 1.
inline std::string plural(unsigned long long n, const std::string& noun,
                          const std::string& pluralNoun = "") {
  return std::to_string(n) + " " + (n == 1 ? noun : pluralNoun.empty() ? noun + "s" : pluralNoun);
}

}  // namespace bl
