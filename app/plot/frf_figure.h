#pragma once
// Acceleration frequency response functions of the complete model: |H| from the
// session's force input (its "force" channel's location, else the hull) to the hull's
// horizontal acceleration and to every acceleration channel, by modal superposition
// (core ModalTransfer), on log-log axes, with the identification band shaded.
#include <QString>
#include <optional>
#include <vector>

#include "app/plot/line_plot.h"
#include "core/session/session.h"

namespace spud::plot {

struct FrfOptions {
  std::optional<double> lowHz, highHz;  // unset: a fifth of mode 1 to 1.5 x mode 8 (or the band)
  int points = 2000;                    // log-spaced
};

struct FrfCurve {
  QString label;
  std::vector<double> frequencyHz;
  std::vector<double> magnitude;  // (m/s^2)/N
};

// Throws InputError for a rig or channel the model cannot use; spud::Error when the
// damping is not classical (ModalTransfer's condition).
std::vector<FrfCurve> computeAccelerationFrfs(const Session& s, const FrfOptions& o = {});

std::shared_ptr<LinePlot> makeFrfFigure(const Session& s, const FrfOptions& o = {});

}  // namespace spud::plot
