#pragma once
// A test fixture with a fresh folder of its own for each test: made before
// the test runs, removed after it, named by the process and the test so that
// tests running at once never share one.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include <unistd.h>

class TestWithFolder : public ::testing::Test {
protected:
  void SetUp() override {
    const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
    folder = std::filesystem::temp_directory_path() /
             ("vlf-" + std::string(test->test_suite_name()) + "-" + std::to_string(getpid()) + "-" + test->name());
    std::filesystem::remove_all(folder);
    std::filesystem::create_directories(folder);
  }
  void TearDown() override { std::filesystem::remove_all(folder); }

  std::filesystem::path folder;
};
