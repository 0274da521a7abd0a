#include "did_you_mean.h"

#include <algorithm>
#include <numeric>

namespace bl::app {

size_t editDistance(const std::string& a, const std::string& b) {
  // Optimal string alignment: the table's last three rows (a swap looks back two).
  const size_t n = b.size();
  std::vector<size_t> twoBack(n + 1), back(n + 1), row(n + 1);
  std::iota(back.begin(), back.end(), size_t(0));
  for (size_t i = 1; i <= a.size(); ++i) {
    row[0] = i;
    for (size_t j = 1; j <= n; ++j) {
      row[j] = std::min({back[j] + 1, row[j - 1] + 1, back[j - 1] + (a[i - 1] != b[j - 1])});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        row[j] = std::min(row[j], twoBack[j - 2] + 1);
    }
    std::swap(twoBack, back);
    std::swap(back, row);
  }
  return back[n];
}

std::string closestName(const std::string& typed, const std::vector<std::string>& known) {
  std::string best;
  size_t bestDistance = std::max<size_t>(1, typed.size() / 3) + 1;
  for (const std::string& name : known) {
    const size_t d = editDistance(typed, name);
    if (d < bestDistance && d <= std::max<size_t>(1, name.size() / 3)) {
      best = name;
      bestDistance = d;
    }
  }
  return best;
}

}  // namespace bl::app
