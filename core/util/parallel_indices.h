#pragma once
// A small work queue for independent jobs that each take seconds or more (a record's
// identification): no pool kept between calls, no scheduler of our own.
#include <cstddef>
#include <functional>

namespace spud {

// Runs task(0) ... task(count - 1) on `workers` threads (on the calling thread when one),
// each index taken once, in increasing order of taking. Before each take `stopped` (when
// given) is asked, and true stops the taking; the first exception a task throws stops it
// too, and is rethrown here once every running task has returned.
void forEachIndexInParallel(std::size_t count, int workers, const std::function<void(std::size_t)>& task,
                            const std::function<bool()>& stopped = {});

}  // namespace spud
