#pragma once
// A fresh directory under the system temp dir, removed when the test ends.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>
#include <string>

namespace camstick::testing {

class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::random_device device;
    path_ = std::filesystem::temp_directory_path() /
            ("camstick_" + std::string(info ? info->name() : "test") + "_" + std::to_string(device()));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace camstick::testing
