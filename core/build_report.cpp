#include "build_report.h"

namespace bl {

void addTiming(std::vector<std::pair<std::string, double>>& timings, const std::string& pass,
               double ms) {
  for (auto& [name, total] : timings)
    if (name == pass) {
      total += ms;
      return;
    }
  timings.emplace_back(pass, ms);
}

void BuildReport::addTiming(const std::string& pass, double ms) {
  bl::addTiming(timingsMs, pass, ms);
}

}  // namespace bl
