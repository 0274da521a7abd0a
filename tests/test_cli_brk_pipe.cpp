// A .brk from a pipe is read only up to the size its header implies (issue 13): after a valid
// file, or after a header claiming more than the machine holds, an endless stream is one line
// and exit 2, not a read until memory runs out. A regular file still reports its exact size.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>

#include "cli_run.h"
#include "core/atlas_file.h"

using bl::testing_cli::lineCount;
using bl::testing_cli::runCli;

namespace {
const std::string kBrk = BL_SOURCE_DIR "/tests/fuzz/corpus/atlas_file/sphere_8bit.brk";

std::string readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::string writeTemp(const std::string& name, const std::string& bytes) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

void expectOneLine(const bl::testing_cli::CliRun& r, int code, const std::string& part) {
  EXPECT_EQ(r.code, code) << r.output;
  EXPECT_EQ(lineCount(r.output), 1u) << r.output;
  EXPECT_NE(r.output.find(part), std::string::npos) << part << "\n" << r.output;
}
}  // namespace

TEST(CliBrkPipe, EndlessInputAfterAValidAtlasIsRefused) {
  const std::string bytes = readBytes(kBrk);
  ASSERT_GT(bytes.size(), bl::kAtlasHeaderBytes);
  auto atlas = bl::decodeAtlas(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
  ASSERT_TRUE(atlas.ok()) << atlas.error();
  // `timeout`: before the fix this read /dev/zero until memory ran out.
  auto r = runCli("info /dev/stdin", false, "(cat '" + kBrk + "'; cat /dev/zero) | timeout 60 ");
  expectOneLine(r, 2,
                "/dev/stdin: trailing bytes: the input goes on past the " +
                    std::to_string(bytes.size()) + " bytes the header implies for " +
                    std::to_string(atlas->brickCount()) + " bricks");
  // The same file through a pipe alone is read.
  auto ok = runCli("info /dev/stdin", false, "cat '" + kBrk + "' | timeout 60 ");
  EXPECT_EQ(ok.code, 0) << ok.output;
}

TEST(CliBrkPipe, HeaderClaimingMoreThanTheMachineIsRefusedBeforeReading) {
  std::string header = readBytes(kBrk).substr(0, bl::kAtlasHeaderBytes);
  const uint64_t count = uint64_t(1) << 40;  // petabytes of samples
  for (int i = 0; i < 8; ++i) header[64 + i] = char((count >> (8 * i)) & 0xff);
  const std::string path = writeTemp("bl_huge_header.brk", header);
  auto r = runCli("info /dev/stdin", false, "(cat '" + path + "'; cat /dev/zero) | timeout 60 ");
  expectOneLine(r, 2, "/dev/stdin: the header's 1099511627776 bricks need ");
  EXPECT_NE(r.output.find(" available ("), std::string::npos) << r.output;
}

TEST(CliBrkPipe, AFileWithTrailingBytesGivesTheirCount) {
  const std::string path = writeTemp("bl_trailing.brk", readBytes(kBrk) + std::string(5, '\0'));
  auto a = bl::readAtlas(path);
  ASSERT_FALSE(a.ok());
  EXPECT_EQ(a.error().rfind(path + ": 5 trailing bytes: expected ", 0), 0u) << a.error();
  auto ok = bl::readAtlas(kBrk);
  EXPECT_TRUE(ok.ok()) << ok.error();
}
