#pragma once
// Time-axis analysis of an imported record: sample interval, segments, uniformity, and
// optional resampling onto a uniform grid. Internal to acquisition/scope.
#include <cstddef>
#include <functional>
#include <vector>

#include "acquisition/scope/scope_record.h"

namespace spud::acq::detail {

// Analyses rec.time (explicit times in s; `lineOf(i)` is the file line of sample i, used
// for messages). Sets sampleInterval, startTime, segmentStarts, maxTimeDeviation,
// uniformTime and warnings. `headerInterval` (NaN if none) is preferred when it agrees
// with the column to `tolerance`. `segmented` allows the time to restart (LeCroy).
// Clears rec.time when the axis is uniform and unsegmented (start + i * interval then
// reproduces it to within the tolerance).
void analyseTimeColumn(ScopeRecord& rec, const std::function<std::size_t(std::size_t)>& lineOf, double headerInterval,
                       double tolerance, bool segmented);

// Linear interpolation of every channel onto start + i * sampleInterval over the span of
// rec.time (single segment only); clears rec.time and sets resampled.
void resampleUniform(ScopeRecord& rec);

}  // namespace spud::acq::detail
