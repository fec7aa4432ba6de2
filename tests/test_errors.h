// Helpers for the tests of bad input: the message an expected exception carries, and a
// file written for one test.
#pragma once

#include <gtest/gtest.h>

#include <exception>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace dyadsim::test {

// The message of the E that f throws; "" and a test failure if f throws nothing, or the
// message and a failure if it throws something else.
template <class E = std::invalid_argument, class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "threw something other than the expected error: " << e.what();
    return e.what();
  }
  ADD_FAILURE() << "did not throw";
  return "";
}

// `text`, byte for byte, in the file `name` of GoogleTest's temporary folder. ctest -j runs
// tests in parallel processes: give each test its own name.
inline std::filesystem::path write_temp(const std::string& name, const std::string& text) {
  const std::filesystem::path p = std::filesystem::path(testing::TempDir()) / name;
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

}  // namespace dyadsim::test
