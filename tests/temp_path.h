// temp_path.h — where a test writes its files: bl_<test suite>/<name> under GoogleTest's
// TempDir() (the directory is created; one per suite, so suites running at once never share a
// file name).
#pragma once
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace bl::testing_files {

inline std::string tempPath(const std::string& name) {
  const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string suite = test ? test->test_suite_name() : "no_suite";
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / ("bl_" + suite);
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

}  // namespace bl::testing_files
