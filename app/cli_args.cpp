#include "cli_args.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace bl::app {

bool ArgReader::flag(const std::string& name) {
  for (size_t i = 0; i < m_args.size(); ++i)
    if (m_args[i] == name) {
      m_args.erase(m_args.begin() + long(i));
      return true;
    }
  return false;
}

std::optional<std::string> ArgReader::value(const std::string& name) {
  for (size_t i = 0; i < m_args.size(); ++i) {
    if (m_args[i] != name) continue;
    if (i + 1 >= m_args.size()) {
      setError(name + " needs a value");
      m_args.erase(m_args.begin() + long(i));
      return std::nullopt;
    }
    std::string v = m_args[i + 1];
    m_args.erase(m_args.begin() + long(i), m_args.begin() + long(i) + 2);
    return v;
  }
  return std::nullopt;
}

std::optional<double> ArgReader::number(const std::string& name) {
  auto v = value(name);
  if (!v) return std::nullopt;
  char* end = nullptr;
  double d = std::strtod(v->c_str(), &end);
  if (v->empty() || *end != '\0' || !std::isfinite(d)) {
    setError(name + ": '" + *v + "' is not a finite number");
    return std::nullopt;
  }
  return d;
}

std::optional<uint64_t> ArgReader::count(const std::string& name) {
  auto v = value(name);
  if (!v) return std::nullopt;
  char* end = nullptr;
  unsigned long long n = std::strtoull(v->c_str(), &end, 10);
  if (v->empty() || *end != '\0' || (*v)[0] == '-') {
    setError(name + ": '" + *v + "' is not a non-negative integer");
    return std::nullopt;
  }
  return uint64_t(n);
}

std::optional<std::array<double, 3>> ArgReader::vec3(const std::string& name) {
  auto v = value(name);
  if (!v) return std::nullopt;
  std::array<double, 3> out{};
  const char* p = v->c_str();
  for (size_t i = 0; i < 3; ++i) {
    char* end = nullptr;
    out[i] = std::strtod(p, &end);
    if (end == p || (i < 2 ? *end != ',' : *end != '\0') || !std::isfinite(out[i])) {
      setError(name + ": '" + *v + "' is not three numbers x,y,z");
      return std::nullopt;
    }
    p = end + 1;
  }
  return out;
}

std::vector<std::string> ArgReader::positionals() {
  std::vector<std::string> out;
  for (const auto& a : m_args) {
    if (a.size() > 1 && a[0] == '-' && a != "-") {
      setError("unknown option " + a + " (see bricklayer " + m_command + " --help)");
      continue;
    }
    out.push_back(a);
  }
  return out;
}

int ArgReader::fail() const {
  std::fprintf(stderr, "bricklayer %s: %s\n", m_command.c_str(), m_error.c_str());
  return 2;
}

void readEvalKernel(ArgReader& r, EvalKernel& out) {
  auto name = r.value("--eval-kernel");
  if (!name || r.failed()) return;
  if (!parseEvalKernel(*name, out))
    r.setError("--eval-kernel: '" + *name +
               "' is not one of column, column-shared, half-shared, sample-shared");
}

}  // namespace bl::app
