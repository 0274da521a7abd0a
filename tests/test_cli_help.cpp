// The CLI's help and parser through the real binary (issue 12): README.md's command list is
// what `bricklayer --help` prints, every option its examples use exists, `--opt=value`, "did
// you mean", `--version`, `-` for stdin / stdout, output extensions, singular counts.
// GCC 12 at -O1 with -fsanitize=address (build-asan) flags libstdc++'s own <regex> internals
// (std::function members of its NFA states) as maybe-uninitialized: a false positive in the
// library's code, not ours, and -Werror makes it fatal.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "cli_run.h"
#include "core/plural.h"
#include "temp_path.h"

using bl::testing_files::tempPath;

using bl::testing_cli::lineCount;
using bl::testing_cli::expectUsageError;
using bl::testing_cli::runCli;

namespace {
const std::string kScene = BL_SOURCE_DIR "/scenes/default.json";
const std::string kCli = std::string("'") + BL_CLI_PATH + "'";

std::string fileText(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

// The fenced blocks (```) of README.md's "## Commands" section, in order.
std::vector<std::string> readmeCommandBlocks() {
  const std::string readme = fileText(BL_SOURCE_DIR "/README.md");
  const size_t start = readme.find("\n## Commands\n");
  const size_t end = readme.find("\n## ", start + 1);
  std::vector<std::string> blocks;
  if (start == std::string::npos) return blocks;
  const std::string section = readme.substr(start, end - start);
  for (size_t at = 0;;) {
    const size_t open = section.find("```\n", at);
    if (open == std::string::npos) break;
    const size_t close = section.find("\n```", open + 4);
    if (close == std::string::npos) break;
    blocks.push_back(section.substr(open + 4, close + 1 - (open + 4)));
    at = close + 4;
  }
  return blocks;
}

}  // namespace

// The first block of README's "Commands" is `bricklayer --help`, verbatim: a command added,
// renamed or described differently in app/main.cpp fails here until the README says so too.
TEST(CliHelp, ReadmeCommandListIsTheHelpOutput) {
  const auto blocks = readmeCommandBlocks();
  ASSERT_GE(blocks.size(), 2u) << "README.md: ## Commands needs the --help block and the forms";
  auto help = runCli("--help", /*stdoutOnly=*/true);
  ASSERT_EQ(help.code, 0);
  EXPECT_EQ(blocks[0], help.output);
}

// The second block gives each command's usual forms: every --option it names for a command is
// one that command's --help lists (an option renamed or removed fails here).
TEST(CliHelp, ReadmeFormsUseOptionsTheCommandsHave) {
  const auto blocks = readmeCommandBlocks();
  ASSERT_GE(blocks.size(), 2u);
  std::istringstream lines(blocks[1]);
  std::string command;
  std::set<std::string> checked;
  const std::regex option("--[a-z0-9][a-z0-9-]*");
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("bricklayer ", 0) == 0) {
      std::istringstream words(line.substr(11));
      words >> command;
    }
    ASSERT_FALSE(command.empty()) << line;
    const std::string code = line.substr(0, line.find(" # "));  // comments may name others'
    auto help = runCli(command + " --help", /*stdoutOnly=*/true);
    ASSERT_EQ(help.code, 0) << command;
    for (std::sregex_iterator m(code.begin(), code.end(), option), e; m != e; ++m) {
      const std::string name = m->str();
      // As the help lists it: "  --name" then a space, a comma or the line's end.
      const std::regex listed("\n  (-[a-z], ?)?" + name + "[ ,\n]");
      EXPECT_TRUE(std::regex_search(help.output, listed))
          << "README: 'bricklayer " << command << " ... " << name << "' but " << command
          << " --help has no " << name;
      checked.insert(command + " " + name);
    }
  }
  EXPECT_GT(checked.size(), 30u);  // the block was read
}

TEST(CliHelp, EveryCommandHasGeneratedHelp) {
  for (const char* cmd : {"build", "render", "diff", "compare", "info", "gen", "devices", "mesh",
                          "vdb", "bench", "view"}) {
    auto r = runCli(std::string(cmd) + " --help", /*stdoutOnly=*/true);
    EXPECT_EQ(r.code, 0) << cmd;
    EXPECT_EQ(r.output.rfind(std::string("usage: bricklayer ") + cmd, 0), 0u) << r.output;
    EXPECT_NE(r.output.find("\n  -h, --help"), std::string::npos) << r.output;
    auto h = runCli(std::string(cmd) + " -h", /*stdoutOnly=*/true);
    EXPECT_EQ(h.output, r.output) << cmd;
  }
}

TEST(CliHelp, UnknownOptionOrCommandSuggestsTheNearestName) {
  expectUsageError("build " + kScene + " --voxel-sise 0.1",
                   "bricklayer build: unknown option --voxel-sise (did you mean --voxel-size?)");
  expectUsageError("render " + kScene + " --out x.png --widht=10",
                   "bricklayer render: unknown option --widht (did you mean --width?)");
  expectUsageError("info x.brk --frobnicate",
                   "bricklayer info: unknown option --frobnicate (see bricklayer info --help)");
  expectUsageError("compare " + kScene + " --backend vulkan",
                   "unknown option --backend (did you mean --backends?)");
  expectUsageError("biuld " + kScene, "bricklayer: unknown command 'biuld' (did you mean build?)");
  expectUsageError("rendr", "unknown command 'rendr' (did you mean render?)");
  expectUsageError("devices extra", "bricklayer devices: unexpected argument 'extra'");
  expectUsageError("build " + kScene + " --out", "bricklayer build: --out");
}

// --opt=value is --opt value; a value option given twice takes the last.
TEST(CliHelp, EqualsFormAndRepeatedOptions) {
  auto a = runCli("gen drops --edits=3 --seed=7", true);
  auto b = runCli("gen drops --edits 3 --seed 7", true);
  ASSERT_EQ(a.code, 0) << a.output;
  EXPECT_EQ(a.output, b.output);
  auto c = runCli("gen drops --edits 9 --edits 3 --seed 7", true);
  EXPECT_EQ(c.output, b.output);
  expectUsageError("gen drops --edits=0", "--edits: must be in 1..65535 (got 0)");
  expectUsageError("build " + kScene + " --threads=4x",
                   "--threads: '4x' is not a non-negative integer");
}

TEST(CliHelp, VersionNamesTheProjectVersionAndRevision) {
  auto r = runCli("--version", true);
  EXPECT_EQ(r.code, 0);
  EXPECT_TRUE(std::regex_match(
      r.output, std::regex("bricklayer [0-9]+\\.[0-9]+(\\.[0-9]+)? \\([^ ()]+\\)\n")))
      << r.output;
}

// `gen ... | bricklayer build -`, and `build --out -` writes the .brk itself to stdout.
TEST(CliHelp, DashIsStdinForScenesAndStdoutForTheAtlas) {
  const std::string viaPipe = tempPath("pipe.brk"), viaFile = tempPath("file.brk");
  const std::string scene = tempPath("drops.json");
  ASSERT_EQ(runCli("gen drops --edits 6 > '" + scene + "'").code, 0);
  auto piped = runCli("build - --backend cpu --out '" + viaPipe + "'", false,
                      kCli + " gen drops --edits 6 | ");
  ASSERT_EQ(piped.code, 0) << piped.output;
  EXPECT_NE(piped.output.find("stdin: 6 edits"), std::string::npos) << piped.output;
  ASSERT_EQ(runCli("build '" + scene + "' --backend cpu --out '" + viaFile + "'").code, 0);
  EXPECT_EQ(fileText(viaPipe), fileText(viaFile));

  const std::string viaStdout = tempPath("stdout.brk");
  // The group's stderr (the summary) comes back; stdout (the atlas) goes to the file.
  auto out =
      runCli("build '" + scene + "' --backend cpu --out - > '" + viaStdout + "'; }", false, "{ ");
  ASSERT_EQ(out.code, 0) << out.output;
  EXPECT_NE(out.output.find("wrote stdout"), std::string::npos) << out.output;
  EXPECT_EQ(fileText(viaStdout), fileText(viaFile));
  expectUsageError("build '" + scene + "' --backend cpu --out - --json",
                   "--out - and --json both write stdout");

  auto bad = runCli("build - --backend cpu", false, "echo '{\"edits\": 3}' | ");
  EXPECT_EQ(bad.code, 2);
  EXPECT_EQ(bad.output.rfind("stdin: ", 0), 0u) << bad.output;
}

TEST(CliHelp, OutputPathsAreCheckedByExtension) {
  expectUsageError("render " + kScene + " --backend cpu --out x.jpg",
                   "bricklayer render: --out: x.jpg: only .png is written");
  expectUsageError("build " + kScene + " --backend cpu --out x.json",
                   "bricklayer build: --out: x.json: only .brk is written");
  auto upper = runCli("render " + kScene + " --backend cpu --width 8 --height 8 --out '" +
                      tempPath("X.PNG") + "'");
  EXPECT_EQ(upper.code, 0) << upper.output;
}

TEST(CliHelp, BuildWithoutOutSaysNothingWasWritten) {
  auto r = runCli("build " + kScene + " --backend cpu --voxel-size 0.1");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("bricklayer build: no --out F.brk given: nothing was written"),
            std::string::npos)
      << r.output;
  auto json = runCli("build " + kScene + " --backend cpu --voxel-size 0.1 --json", true);
  EXPECT_EQ(json.output.find("nothing was written"), std::string::npos);
}

TEST(CliHelp, CountsAreSingularForOne) {
  EXPECT_EQ(bl::plural(1, "edit"), "1 edit");
  EXPECT_EQ(bl::plural(0, "edit"), "0 edits");
  EXPECT_EQ(bl::plural(2, "vertex", "vertices"), "2 vertices");
  EXPECT_EQ(bl::plural(1, "vertex", "vertices"), "1 vertex");
  // The pool alone: one edit, one level line.
  auto r =
      runCli("build - --backend cpu --voxel-size 0.5", false, kCli + " gen drops --edits 1 | ");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("stdin: 1 edit, "), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find(" 1 edits"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find(" 1 levels"), std::string::npos) << r.output;
  // A --device past the last: "there is only 1 Vulkan device" on a machine with one.
  auto devices = runCli("devices --json", true);
  const auto listed = nlohmann::json::parse(devices.output);
  size_t count = 0;
  for (const auto& d : listed["devices"]) count += d["api"] == "vulkan";
  auto past = runCli("build " + kScene + " --backend vulkan --device 99");
  EXPECT_EQ(past.code, 2) << past.output;
  EXPECT_NE(past.output.find("there " + std::string(count == 1 ? "is" : "are") + " only " +
                             bl::plural(count, "Vulkan device") + " (see"),
            std::string::npos)
      << past.output;
}
