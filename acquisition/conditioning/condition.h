#pragma once
// Per-channel conditioning of calibrated signals: DC offset removal (whole record or a
// pre-trigger window) and a known channel delay. Values in any unit; times in s.
#include <cstddef>
#include <string>
#include <vector>

namespace spud::acq {

enum class DcRemoval { None, WholeRecord, PreTrigger };

struct ConditioningOptions {
  DcRemoval dc = DcRemoval::None;
  // PreTrigger: the mean of the samples with time < preTriggerEnd (s; 0 = the trigger).
  double preTriggerEnd = 0.0;
  bool applyDelay = true;  // shift channels by the session's `delay`
};

// Mean of the samples selected by `mode` (NaN samples ignored). `startTime`, `dt` give
// the time of sample i as startTime + i*dt. Throws spud::InputError (where = `what`) for
// PreTrigger when no sample lies before preTriggerEnd.
double dcOffset(const std::vector<double>& x, double startTime, double dt, const ConditioningOptions& o,
                const std::string& what);

// y(t) = x(t + delay) by linear interpolation: a channel that lags by `delay` seconds
// is moved back onto the common time base. Ends hold the first/last value.
std::vector<double> advanceByDelay(const std::vector<double>& x, double dt, double delay);

}  // namespace spud::acq
