#include "cli.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/did_you_mean.h"
#include "core/scene.h"

namespace bl::app {

namespace {

// CLI11's layout with our usage line first: "usage: bricklayer build SCENE.json [options]",
// the paragraph, then the option table (CLI11 indents a help text's continuation lines).
class HelpFormatter : public CLI::Formatter {
 public:
  HelpFormatter(std::string usage, std::string about)
      : m_usage(std::move(usage)), m_about(std::move(about)) {
    column_width(24);
    label("Positionals", "arguments");
  }
  std::string make_help(const CLI::App* app, std::string, CLI::AppFormatMode mode) const override {
    std::string out = m_usage + "\n";
    if (!m_about.empty()) out += "\n" + m_about + "\n";
    out += make_positionals(app);
    out += make_groups(app, mode);
    const std::string footer = make_footer(app);
    if (!footer.empty()) out += "\n" + footer;
    return out;
  }
  // "-h, --help".
  std::string make_option_name(const CLI::Option* opt, bool positional) const override {
    if (positional) return opt->get_name(true, false);
    std::string names;
    for (const std::string& s : opt->get_snames()) names += "-" + s + ", ";
    for (const std::string& l : opt->get_lnames()) names += "--" + l + ", ";
    return names.substr(0, names.size() - 2);
  }
  // "--out F.brk", not "--out F.brk REQUIRED" or "TEXT ...".
  std::string make_option_opts(const CLI::Option* opt) const override {
    return opt->get_type_name().empty() || opt->get_type_size() == 0 ? std::string()
                                                                     : " " + opt->get_type_name();
  }

 private:
  std::string m_usage, m_about;
};

// One printable line of what the user typed.
std::string shown(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (out.size() >= 60) break;
    out += (c >= 0x20 && c < 0x7f) ? c : '?';
  }
  return out;
}

bool isDecimal(const std::string& v) {
  return !v.empty() && std::all_of(v.begin(), v.end(), [](char c) { return c >= '0' && c <= '9'; });
}

}  // namespace

struct CommandLine::Impl {
  CLI::App app;
  // Stable addresses for the values handed out by reference.
  std::deque<bool> flags;
  std::deque<std::optional<std::string>> texts;
  std::deque<std::optional<double>> numbers;
  std::deque<std::optional<uint64_t>> counts;
  std::deque<std::optional<std::array<double, 3>>> vec3s;
  std::deque<std::optional<bool>> switches;
  std::deque<std::vector<std::string>> positionals;
  std::vector<std::function<void()>> afterParse;
  std::vector<std::string> optionNames;  // for "did you mean"
  std::vector<std::string> valueNames;   // options that take a value
  bool hasPositionals = false;

  Impl(std::string name, std::string synopsis, std::string about)
      : app(about, "bricklayer " + name) {
    app.formatter(std::make_shared<HelpFormatter>(
        "usage: bricklayer " + name + (synopsis.empty() ? "" : " " + synopsis), about));
    app.option_defaults()->group("options");
    app.set_help_flag("-h,--help", "print this help and exit");
  }

  // A value option whose string goes to `take` (which converts it and records any error).
  CLI::Option* addValue(const std::string& name, const std::string& valueName,
                        const std::string& help, std::function<void(const std::string&)> take) {
    optionNames.push_back(name);
    valueNames.push_back(name);
    CLI::Option* o = app.add_option(
        name,
        [take = std::move(take)](const CLI::results_t& res) {
          if (!res.empty()) take(res.back());
          return true;
        },
        help);
    o->type_name(valueName);
    o->type_size(1);
    o->expected(1);
    o->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
    return o;
  }
};

CommandLine::CommandLine(std::string command, std::string synopsis, std::string about)
    : m_command(command),
      m_impl(std::make_unique<Impl>(std::move(command), std::move(synopsis), std::move(about))) {}

CommandLine::~CommandLine() = default;

const bool& CommandLine::flag(const std::string& name, const std::string& help) {
  bool& slot = m_impl->flags.emplace_back(false);
  m_impl->optionNames.push_back(name);
  m_impl->app.add_flag(name, slot, help);
  return slot;
}

const std::optional<std::string>& CommandLine::text(const std::string& name,
                                                    const std::string& valueName,
                                                    const std::string& help) {
  auto& slot = m_impl->texts.emplace_back();
  m_impl->addValue(name, valueName, help, [&slot](const std::string& v) { slot = v; });
  return slot;
}

const std::optional<bool>& CommandLine::onOff(const std::string& name, const std::string& help) {
  auto& slot = m_impl->switches.emplace_back();
  m_impl->addValue(name, "on|off", help, [this, &slot, name](const std::string& v) {
    if (v != "on" && v != "off") return setError(name + " must be on or off");
    slot = v == "on";
  });
  return slot;
}

const std::optional<double>& CommandLine::number(const std::string& name,
                                                 const std::string& valueName,
                                                 const std::string& help,
                                                 std::function<std::string(double)> check) {
  auto& slot = m_impl->numbers.emplace_back();
  m_impl->addValue(name, valueName, help, [this, &slot, name, check](const std::string& v) {
    char* end = nullptr;
    const double d = std::strtod(v.c_str(), &end);
    if (v.empty() || *end != '\0' || !std::isfinite(d))
      return setError(name + ": '" + shown(v) + "' is not a finite number");
    if (check)
      if (std::string e = check(d); !e.empty()) return setError(e);
    slot = d;
  });
  return slot;
}

const std::optional<uint64_t>& CommandLine::count(const std::string& name,
                                                  const std::string& valueName,
                                                  const std::string& help) {
  return count(name, valueName, help, 0, UINT64_MAX);
}

const std::optional<uint64_t>& CommandLine::count(const std::string& name,
                                                  const std::string& valueName,
                                                  const std::string& help, uint64_t lo,
                                                  uint64_t hi) {
  auto& slot = m_impl->counts.emplace_back();
  m_impl->addValue(name, valueName, help, [this, &slot, name, lo, hi](const std::string& v) {
    // Decimal digits only: strtoull alone would take " 5", "+5" and "-1" (as 2^64 - 1).
    if (!isDecimal(v)) return setError(name + ": '" + shown(v) + "' is not a non-negative integer");
    errno = 0;
    const unsigned long long n = std::strtoull(v.c_str(), nullptr, 10);
    if (errno == ERANGE)
      return setError(name + ": '" + shown(v) + "' is too large (at most 18446744073709551615)");
    if (n < lo || n > hi)
      return setError(name + ": must be in " + std::to_string(lo) + ".." + std::to_string(hi) +
                      " (got " + std::to_string(n) + ")");
    slot = uint64_t(n);
  });
  return slot;
}

const std::optional<std::array<double, 3>>& CommandLine::vec3(const std::string& name,
                                                              const std::string& help) {
  auto& slot = m_impl->vec3s.emplace_back();
  m_impl->addValue(name, "x,y,z", help, [this, &slot, name](const std::string& v) {
    std::array<double, 3> out{};
    const char* p = v.c_str();
    for (size_t i = 0; i < 3; ++i) {
      char* end = nullptr;
      out[i] = std::strtod(p, &end);
      if (end == p || (i < 2 ? *end != ',' : *end != '\0') || !std::isfinite(out[i]))
        return setError(name + ": '" + shown(v) + "' is not three numbers x,y,z");
      p = end + 1;
    }
    slot = out;
  });
  return slot;
}

const std::vector<std::string>& CommandLine::positionals(const std::string& name,
                                                         const std::string& help) {
  auto& slot = m_impl->positionals.emplace_back();
  m_impl->app.add_option(name, slot, help)->type_name("");
  m_impl->hasPositionals = true;
  return slot;
}

void CommandLine::afterParse(std::function<void()> check) {
  m_impl->afterParse.push_back(std::move(check));
}

void CommandLine::footer(const std::string& text) {
  m_impl->app.footer(text);
}

std::string CommandLine::help() const {
  return m_impl->app.help();
}

std::optional<int> CommandLine::parse(const Args& args) {
  // "--out" last, its value missing: said in our words rather than CLI11's.
  if (!args.empty()) {
    const auto& names = m_impl->valueNames;
    if (std::find(names.begin(), names.end(), args.back()) != names.end()) {
      setError(args.back() + " needs a value");
      if (std::find(args.begin(), args.end(), "--help") == args.end() &&
          std::find(args.begin(), args.end(), "-h") == args.end())
        return fail();
      m_error.clear();
    }
  }
  std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 takes them reversed
  try {
    m_impl->app.parse(std::move(reversed));
  } catch (const CLI::CallForHelp&) {
    std::fputs(help().c_str(), stdout);
    return kExitOk;
  } catch (const CLI::ExtrasError&) {
    // A value error comes first (its option was recognised); then the first stray argument.
    if (!failed()) {
      const std::vector<std::string> extras = m_impl->app.remaining();
      const std::string first = extras.empty() ? std::string("?") : extras.front();
      if (first.size() > 1 && first[0] == '-') {
        const std::string typed = first.substr(0, first.find('='));
        const std::string near = closestName(typed, m_impl->optionNames);
        setError("unknown option " + shown(typed) +
                 (near.empty() ? " (see bricklayer " + m_command + " --help)"
                               : " (did you mean " + near + "?)"));
      } else {
        setError("unexpected argument '" + shown(first) + "' (see bricklayer " + m_command +
                 " --help)");
      }
    }
    return fail();
  } catch (const CLI::ParseError& e) {
    if (!failed()) {
      // CLI11's own words, on one line: e.g. "--out: 1 required F.brk missing".
      std::string what = e.what();
      std::replace(what.begin(), what.end(), '\n', ' ');
      setError(what);
    }
    return fail();
  }
  for (const auto& check : m_impl->afterParse) check();
  if (failed()) return fail();
  return std::nullopt;
}

int CommandLine::fail() const {
  std::fprintf(stderr, "bricklayer %s: %s\n", m_command.c_str(), m_error.c_str());
  return kExitInput;
}

const std::optional<uint64_t>& threadsOption(CommandLine& cl, const std::string& help) {
  return cl.count("--threads", "N",
                  help.empty()
                      ? "CPU threads, 1.." + std::to_string(kMaxThreads) + " (default: all cores)"
                      : help,
                  1, kMaxThreads);
}

bool voxelSizeError(const std::string& name, double v, std::string& error) {
  if (v >= kMinSceneLength && v <= kMaxSceneLength) return false;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", v);
  error = name + ": must be in [1e-6, 1e7], the range of a scene's voxel_size (got " + buf + ")";
  return true;
}

const std::optional<double>& voxelSizeOption(CommandLine& cl, const std::string& help) {
  return cl.number("--voxel-size", "V", help, [](double v) {
    std::string error;
    voxelSizeError("--voxel-size", v, error);
    return error;
  });
}

void evalKernelOption(CommandLine& cl, EvalKernel& out, const std::string& help) {
  const auto& name = cl.text("--eval-kernel", "K", help);
  cl.afterParse([&cl, &name, &out] {
    if (name && !parseEvalKernel(*name, out))
      cl.setError("--eval-kernel: '" + *name +
                  "' is not one of column, column-shared, half-shared, sample-shared");
  });
}

JsonFlags jsonOptions(CommandLine& cl, const std::string& help) {
  JsonFlags f{cl.flag("--json", help),
              cl.flag("--pretty", "with --json: the object indented over several lines")};
  cl.afterParse([&cl, f] {
    if (f.pretty && !f.json) cl.setError("--pretty formats --json: give both");
  });
  return f;
}

std::string JsonFlags::dump(const std::string& text) const {
  if (!pretty) return text;
  return nlohmann::ordered_json::parse(text).dump(2);
}

}  // namespace bl::app
