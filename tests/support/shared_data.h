#pragma once
// Access to the shared research data (../shared beside the checkout).
//
// Tests that need it run when it is there. When it is missing they skip with
// a message, except under CI=true, where a missing data set is a failure:
// CI always has ../shared, so its absence means the set-up is broken.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace rrrt::test {

inline std::string omplapp_dir() { return RRRT_OMPLAPP_DIR; }

/// The shared OMPL.app files with `extension` (".cfg", ".path"), sorted.
inline std::vector<std::filesystem::path> omplapp_files(const std::string& extension) {
  std::vector<std::filesystem::path> out;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(omplapp_dir(), ec))
    if (entry.path().extension() == extension) out.push_back(entry.path());
  std::sort(out.begin(), out.end());
  return out;
}

inline bool running_in_ci() {
  const char* ci = std::getenv("CI");
  return ci != nullptr && std::string(ci) == "true";
}

}  // namespace rrrt::test

/// Skips the current test (or fails it under CI=true) unless `path` exists.
#define RRRT_REQUIRE_SHARED_FILE(path)                                                      \
  do {                                                                                      \
    const std::string rrrt_required_path_ = (path);                                         \
    if (!std::filesystem::exists(rrrt_required_path_)) {                                    \
      if (::rrrt::test::running_in_ci()) {                                                  \
        FAIL() << "shared data missing under CI=true: " << rrrt_required_path_;             \
      } else {                                                                              \
        GTEST_SKIP() << "shared data not found (needs ../shared): " << rrrt_required_path_; \
      }                                                                                     \
    }                                                                                       \
  } while (0)
