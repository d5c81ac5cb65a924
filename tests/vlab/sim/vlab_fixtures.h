#pragma once
// Small virtual-lab cases for the tests.
#include <filesystem>
#include <string>
#include <unistd.h>

#include "tools/virtual_lab/vlab_case.h"

namespace spud::vlab::test {

// The default case cut down: 2 shaker records of `points`, 1 impact record.
inline VlabCase smallCase(int points = 2000) {
  VlabCase c = defaultCase();
  c.scope.points = points;
  c.shaker.records = 2;
  c.shaker.excitation.count = 2;
  c.impact.records = 1;
  return c;
}

// No P-delta and axially rigid legs (A x 1e4 at the same mass per length): the
// textbook sway formulas ignore the hull rotation that the legs' axial strain allows
// (1.8% of the sway compliance on the lab rig, kept in the truth model).
inline VlabCase noPdelta() {
  VlabCase c = defaultCase();
  c.session.rig.geometricStiffness = false;
  for (LegSpec& l : c.session.rig.legs) {
    l.A *= 1e4;
    l.density /= 1e4;
  }
  return c;
}

// A fresh empty temporary folder for one test.
inline std::filesystem::path tempDir(const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() / ("spudlab_vlab_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

}  // namespace spud::vlab::test
