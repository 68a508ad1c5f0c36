// Shared test helpers: temporary files and assertions on error messages.
#pragma once

#include "csd/errors.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <unistd.h>

namespace csdtest {

inline std::string data(const std::string &name) {
  return std::string(CSD_TEST_DATA) + "/" + name;
}

// A file under the test's temporary directory, removed at the end of the test.
class TempFile {
 public:
  explicit TempFile(const std::string &content, const std::string &suffix = ".txt") {
    const auto *info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = ::testing::TempDir() + "csd_" + info->test_suite_name() + "_" + info->name() + "_" +
            std::to_string(counter()++) + "_" + std::to_string(::getpid()) + suffix;
    std::ofstream(path_) << content;
  }
  ~TempFile() { std::remove(path_.c_str()); }
  const std::string &path() const { return path_; }

 private:
  static int &counter() {
    static int c = 0;
    return c;
  }
  std::string path_;
};

// Runs f, expects an exception of type E whose message contains every fragment.
template <class E, class F> void expect_error(F &&f, std::initializer_list<std::string> fragments) {
  try {
    f();
    ADD_FAILURE() << "no exception thrown";
  } catch (const E &e) {
    const std::string msg = e.what();
    for (const auto &frag : fragments)
      EXPECT_NE(msg.find(frag), std::string::npos) << "message: " << msg << "\nlacks: " << frag;
  }
}

} // namespace csdtest
