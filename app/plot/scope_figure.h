#pragma once
// Time plots of every channel of an imported oscilloscope record, one panel per channel
// on a shared time axis; clipped samples (overflow markers, infinities, samples at or
// beyond the rails) are marked in red and counted in the panel's note, together with
// invalid (empty) samples and the session's channel map entry when given.
#include <optional>
#include <vector>

#include "acquisition/scope/scope_record.h"
#include "app/plot/figure_grid.h"
#include "core/session/session.h"

namespace spud::plot {

struct ScopeFigureOptions {
  std::optional<double> railLow, railHigh;  // V; samples at or beyond are highlighted
  std::vector<ChannelSpec> channelMap;      // session channels, to name what each measures
};

// Indices of the samples of `ch` that count as clipped under `o` (at most `limit`).
std::vector<std::size_t> clippedIndices(const acq::ScopeChannel& ch, const ScopeFigureOptions& o,
                                        std::size_t limit = 100000);

std::shared_ptr<FigureGrid> makeScopeFigure(const acq::ScopeRecord& rec, const ScopeFigureOptions& o = {});

}  // namespace spud::plot
