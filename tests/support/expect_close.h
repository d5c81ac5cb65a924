#pragma once
// Tolerance helpers shared by the tests.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace spud::test {

// Relative difference |a-b| / |ref|; ref defaults to b.
inline double relErr(double a, double b) { return std::abs(a - b) / std::abs(b); }

inline ::testing::AssertionResult relClose(double actual, double expected, double tol) {
  const double e = relErr(actual, expected);
  if (e <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "actual " << actual << " vs expected " << expected
                                       << ": relative error " << e << " > " << tol;
}

inline std::string resourcePath(const std::string& rel) { return std::string(SPUDLAB_RESOURCE_DIR) + "/" + rel; }
inline std::string sharedPath(const std::string& rel) { return std::string(SPUDLAB_SHARED_DIR) + "/" + rel; }
inline std::string testDataPath(const std::string& rel) { return std::string(SPUDLAB_TEST_DATA_DIR) + "/" + rel; }

}  // namespace spud::test
