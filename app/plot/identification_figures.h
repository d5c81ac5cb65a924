#pragma once
// The identification's progress and result as pictures (issue 9): best and mean fitness per
// generation, each unknown's best value inside the SSRM search limits as they narrow from
// run to run, and the measured response against the one simulated with the current best
// (time history or PSD). The desktop application redraws them live from the GA's
// generation reports; they take plain data so tests and the CLI can draw them too.
#include <QString>
#include <vector>

#include "app/plot/figure.h"

namespace spud::plot {

// One GA generation as reported, in physical units.
struct GenerationSample {
  int run = 0, generation = 0;  // both from 1
  double bestFitness = 0.0, meanFitness = 0.0;
  std::vector<double> best, lo, hi;  // per unknown: best value and the current search limits
};

struct IdentificationHistory {
  QString record;                 // e.g. "F1, frequency domain"
  std::vector<QString> unknowns;  // axis labels with units, e.g. "support_kr (N m/rad)"
  int generationsPerRun = 1;      // x axis: (run - 1) * generationsPerRun + generation
  std::vector<GenerationSample> samples;
};

struct ResponseOverlay {
  QString title;
  bool frequency = false;  // x in Hz and y a PSD on a log axis; else x in s
  QString yLabel;          // with the unit
  std::vector<double> x, measured, simulated;
};

FigurePtr fitnessHistoryFigure(const IdentificationHistory& h);
// One panel per unknown.
FigurePtr parameterHistoryFigure(const IdentificationHistory& h);
FigurePtr responseOverlayFigure(const ResponseOverlay& o);

}  // namespace spud::plot
