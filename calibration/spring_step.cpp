#include "calibration/spring_step.h"

namespace spud::cal {

double plateRotation(const SpringStep& s, double halfLength) { return 0.5 * (s.d1 + s.d2) / halfLength; }
double plateMoment(const SpringStep& s, double halfLength) { return s.force * halfLength; }
double stepStiffness(const SpringStep& s, double halfLength) {
  return plateMoment(s, halfLength) / plateRotation(s, halfLength);
}

}  // namespace spud::cal
