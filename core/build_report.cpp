#include "build_report.h"

namespace bl {

void BuildReport::addTiming(const std::string& pass, double ms) {
  for (auto& [name, total] : timingsMs)
    if (name == pass) {
      total += ms;
      return;
    }
  timingsMs.emplace_back(pass, ms);
}

}  // namespace bl
