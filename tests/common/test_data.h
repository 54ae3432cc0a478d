// tests/common/test_data.h — where the shared real data lives, and how a test
// that needs it behaves when it is absent.
//
// On CI (CI=true) ../shared/data must be there: a missing file fails the test.
// Elsewhere a test without the data skips and says why.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

namespace svs::test {

inline std::filesystem::path shared_data_dir() {
  if (const char* env = std::getenv("SVS_SHARED_DATA")) return env;
  return SVS_SHARED_DATA_DIR;  // set by tests/CMakeLists.txt: <repo>/../shared/data
}

inline bool running_on_ci() {
  const char* ci = std::getenv("CI");
  return ci != nullptr && std::string(ci) == "true";
}

// Full path of a shared data file, relative to shared/data.
inline std::string shared_file(const std::string& relative) {
  return (shared_data_dir() / relative).string();
}

}  // namespace svs::test

// Use at the top of a test body: skips (or fails on CI) when the file is absent.
#define SVS_REQUIRE_SHARED_FILE(relative)                                                     \
  do {                                                                                       \
    const std::string svs_required_path_ = ::svs::test::shared_file(relative);               \
    if (!std::filesystem::exists(svs_required_path_)) {                                      \
      if (::svs::test::running_on_ci()) {                                                    \
        FAIL() << "shared data file missing on CI: " << svs_required_path_;                 \
      }                                                                                      \
      GTEST_SKIP() << "shared data absent (" << svs_required_path_                           \
                   << "); clone with ../shared beside the repo to run this test";           \
    }                                                                                        \
  } while (0)
