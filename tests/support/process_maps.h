#pragma once
// Which shared libraries this test process has mapped (/proc/self/maps):
// for the tests that check a module is opened only when first needed.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <string>

namespace rrrt::test {

/// True when a mapped file's path contains `name` ("libOSMesa").
inline bool library_is_mapped(const std::string& name) {
  std::ifstream maps("/proc/self/maps");
  const std::string text((std::istreambuf_iterator<char>(maps)), std::istreambuf_iterator<char>());
  EXPECT_FALSE(text.empty()) << "cannot read /proc/self/maps";
  return text.find(name) != std::string::npos;
}

}  // namespace rrrt::test
