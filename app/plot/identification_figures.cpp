#include "app/plot/identification_figures.h"

#include "app/plot/figure_grid.h"
#include "app/plot/line_plot.h"
#include "app/plot/plot_style.h"

namespace spud::plot {
namespace {

double generationIndex(const IdentificationHistory& h, const GenerationSample& s) {
  return static_cast<double>((s.run - 1) * h.generationsPerRun + s.generation);
}

Series line(const QString& name, int colour, Qt::PenStyle pen = Qt::SolidLine) {
  Series s;
  s.name = name;
  s.colour = seriesColour(colour);
  s.pen = pen;
  return s;
}

}  // namespace

FigurePtr fitnessHistoryFigure(const IdentificationHistory& h) {
  auto plot = std::make_shared<LinePlot>();
  plot->title = QString("Fitness per generation - %1").arg(h.record);
  plot->x = {"generation (all runs)", false, {}, {}};
  plot->y = {"fitness (eq. 3.5 / 4.1)", true, {}, {}};
  Series best = line("best", 0), mean = line("mean of the population", 1, Qt::SolidLine);
  for (const GenerationSample& s : h.samples) {
    const double g = generationIndex(h, s);
    best.x.push_back(g), best.y.push_back(s.bestFitness);
    mean.x.push_back(g), mean.y.push_back(s.meanFitness);
  }
  // The best drawn last: once the population has converged the two curves coincide, and
  // the best is the one to see.
  plot->series = {std::move(mean), std::move(best)};
  // A band per SSRM run shows where the limits were narrowed.
  for (int r = 2; h.generationsPerRun > 0 && !h.samples.empty() && r <= h.samples.back().run; r += 2)
    plot->spans.push_back({double((r - 1) * h.generationsPerRun), double(r * h.generationsPerRun), QString()});
  return plot;
}

FigurePtr parameterHistoryFigure(const IdentificationHistory& h) {
  auto grid = std::make_shared<FigureGrid>();
  grid->title = QString("Best values and SSRM search limits - %1").arg(h.record);
  grid->columns = 1;
  grid->cellSize = QSize(900, 220);
  for (std::size_t k = 0; k < h.unknowns.size(); ++k) {
    auto plot = std::make_shared<LinePlot>();
    plot->x = {"generation (all runs)", false, {}, {}};
    plot->y = {h.unknowns[k], false, {}, {}};
    Series best = line("best", 0), lo = line("search limits", 2, Qt::SolidLine), hi = line(QString(), 2, Qt::SolidLine);
    for (const GenerationSample& s : h.samples) {
      if (k >= s.best.size()) continue;
      const double g = generationIndex(h, s);
      best.x.push_back(g), best.y.push_back(s.best[k]);
      lo.x.push_back(g), lo.y.push_back(s.lo[k]);
      hi.x.push_back(g), hi.y.push_back(s.hi[k]);
    }
    plot->series = {std::move(best), std::move(lo), std::move(hi)};
    plot->legend = k == 0;
    grid->cells.push_back(plot);
  }
  return grid;
}

FigurePtr responseOverlayFigure(const ResponseOverlay& o) {
  auto plot = std::make_shared<LinePlot>();
  plot->title = o.title;
  plot->x = {o.frequency ? "frequency (Hz)" : "time (s)", false, {}, {}};
  plot->y = {o.yLabel, o.frequency, {}, {}};
  Series m = line("measured", 0), s = line("simulated (current best)", 5, Qt::SolidLine);
  m.x = o.x, m.y = o.measured;
  s.x = o.x, s.y = o.simulated;
  m.width = s.width = 1.0;  // dense oscillations: hairlines read better and draw fast
  plot->series = {std::move(m), std::move(s)};
  return plot;
}

}  // namespace spud::plot
