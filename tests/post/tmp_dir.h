// A fresh, empty directory for one test case under the test's temporary directory (FJ_TEST_TMP).
#pragma once

#include <filesystem>
#include <string>

inline std::string fresh_test_dir(const std::string& name) {
  const std::string d = std::string(FJ_TEST_TMP) + "/" + name;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}
