#pragma once
// A user PSD profile as vibration controllers take it: breakpoints (frequency in Hz,
// level in N^2/Hz or g^2/Hz) joined by straight lines on log-log axes, zero outside the
// first and last breakpoint. The excitation generator uses it as the shape of the drive
// spectrum; the absolute level only matters when the scaling to newtons is known.
#include <string>
#include <vector>

namespace spud::acq {

enum class PsdUnit { NewtonSquaredPerHz, GSquaredPerHz };

// "N^2/Hz" or "g^2/Hz" (also "N2/Hz", "g2/Hz"); throws spud::InputError naming `field`.
PsdUnit parsePsdUnit(const std::string& text, const std::string& field);
std::string psdUnitName(PsdUnit u);

struct PsdBreakpoint {
  double frequencyHz = 0.0;
  double level = 0.0;  // unit^2/Hz, > 0 (log-log interpolation needs positive values)
};

class PsdProfile {
 public:
  PsdProfile() = default;
  // Throws spud::InputError naming `field` unless there are >= 2 breakpoints with
  // strictly increasing positive frequencies and positive finite levels.
  PsdProfile(std::vector<PsdBreakpoint> points, PsdUnit unit, const std::string& field = "profile");

  // Parses "f1:L1,f2:L2,..." inline, or, when `text` names an existing file, a CSV/TSV
  // file of "frequency_hz,level" rows (a header line and '#' comments are skipped).
  // Errors name the file and line, or `field` for inline text.
  static PsdProfile parse(const std::string& text, PsdUnit unit, const std::string& field = "profile");

  bool empty() const { return points_.empty(); }
  const std::vector<PsdBreakpoint>& points() const { return points_; }
  PsdUnit unit() const { return unit_; }
  double lowHz() const { return points_.front().frequencyHz; }
  double highHz() const { return points_.back().frequencyHz; }

  // Level (unit^2/Hz) at f by log-log interpolation; 0 outside [lowHz, highHz].
  double level(double frequencyHz) const;
  // RMS (unit) of the profile between lo and hi Hz: sqrt of the exact integral of the
  // log-log segments (a power law on each segment).
  double rms(double loHz, double hiHz) const;

 private:
  std::vector<PsdBreakpoint> points_;
  PsdUnit unit_ = PsdUnit::NewtonSquaredPerHz;
};

}  // namespace spud::acq
