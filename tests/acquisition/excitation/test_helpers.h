#pragma once
// Helpers of the excitation tests: refusal checks and spectral measurements made
// independently of the generator (Welch PSD from core/dsp, plain DFTs).
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <filesystem>
#include <string>
#include <unistd.h>

#include "core/util/error.h"

namespace spud::acq::test {

// Passes when `f` throws spud::InputError whose where() is `field` and whose message
// contains `needle`.
template <class F>
::testing::AssertionResult refuses(F&& f, const std::string& field, const std::string& needle) {
  try {
    f();
  } catch (const spud::InputError& e) {
    if (e.where() != field)
      return ::testing::AssertionFailure() << "refused with field '" << e.where() << "' instead of '" << field
                                           << "': " << e.what();
    if (std::string(e.what()).find(needle) == std::string::npos)
      return ::testing::AssertionFailure() << "message lacks '" << needle << "': " << e.what();
    return ::testing::AssertionSuccess() << e.what();
  } catch (const std::exception& e) {
    return ::testing::AssertionFailure() << "threw a non-InputError: " << e.what();
  }
  return ::testing::AssertionFailure() << "did not refuse";
}

inline double db(double powerRatio) { return 10.0 * std::log10(powerRatio); }

// A fresh empty folder under the system temp dir, removed at scope exit.
struct TempDir {
  std::filesystem::path path;
  explicit TempDir(const std::string& tag) {
    path = std::filesystem::temp_directory_path() /
           ("spudlab-excite-" + tag + "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
};

}  // namespace spud::acq::test
