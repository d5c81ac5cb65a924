// The leg-sway table as `spudlab-cli calibrate legs` fits it (thesis 5.2.2): the
// dead-weight force against the hull's mean displacement, three estimates (through the
// origin, with an offset, robust) and the one the model uses.
#include <algorithm>
#include <memory>
#include <numeric>

#include "app/gui/static_fit_display.h"
#include "app/plot/line_plot.h"
#include "app/plot/plot_style.h"
#include "calibration/static/leg_calibration.h"
#include "calibration/static/legs_csv.h"

namespace spud::gui {

StaticFitDisplay legFitDisplay(const cal::CsvTable& table, double gravity) {
  cal::LegCalibrationOptions o;
  o.gravity = gravity;
  const cal::LegCalibration c = cal::calibrateLegs(cal::readLegsCsv(table), o, table.name());

  auto fit = std::make_shared<plot::LinePlot>();
  fit->title = QStringLiteral("Leg sway: dead-weight force against hull displacement, F = k d [+ b]");
  fit->x.label = QStringLiteral("mean hull displacement d (m)");
  fit->y.label = QStringLiteral("force F = m g (N)");
  fit->series.push_back(
      detail::makeSeries(QStringLiteral("measured"), c.displacement, c.force, plot::seriesColour(0), plot::Series::Style::Markers));

  // The fitted lines at the measured displacements, in increasing order.
  std::vector<std::size_t> order(c.displacement.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return c.displacement[a] < c.displacement[b]; });

  StaticFitDisplay d;
  d.columns = {QStringLiteral("estimate"), QStringLiteral("k (N/m)"), QStringLiteral("standard error (N/m)"),
               QStringLiteral("95% ± (N/m)"), QStringLiteral("offset b (N)"), QStringLiteral("used by the model"),
               QStringLiteral("lack of fit")};
  int colour = 1;
  std::vector<plot::Series> lines;
  for (const cal::LegEstimate& e : c.estimates) {
    const bool chosen = e.method == c.chosen;
    plot::Series line;
    line.name = QString::fromStdString(e.method) + (chosen ? QStringLiteral(" (chosen)") : QString());
    line.x.push_back(0.0);  // from the unloaded state, where the line is its offset b (0 unless fitted)
    line.y.push_back(e.fit.offset.value);
    for (std::size_t i : order) {
      line.x.push_back(c.displacement[i]);
      line.y.push_back(e.fit.fitted[static_cast<Eigen::Index>(i)]);
    }
    line.colour = plot::seriesColour(colour++);
    line.width = chosen ? 2.0 : 1.2;
    line.pen = chosen ? Qt::SolidLine : Qt::DashLine;
    lines.insert(chosen ? lines.end() : lines.begin(), line);  // the chosen line last: drawn on top
    d.rows.push_back({{QString::fromStdString(e.method)}, detail::numberCell(e.fit.slope.value),
                      detail::numberCell(e.fit.slope.stdError, 4), detail::numberCell(e.fit.slope.halfWidth, 4),
                      e.method == "offset" ? detail::numberCell(e.fit.offset.value, 4) : EstimateCell{QStringLiteral("–")},
                      {chosen ? QStringLiteral("yes") : QString()},
                      {detail::lackOfFitText(e.lackOfFit.available, e.lackOfFit.p, e.lackOfFit.verdict)}});
  }

  fit->series.insert(fit->series.end(), lines.begin(), lines.end());
  const double dMax = c.displacement.empty() ? 0.0 : *std::max_element(c.displacement.begin(), c.displacement.end());
  detail::originAxes(*fit, dMax, c.force.empty() ? 0.0 : *std::max_element(c.force.begin(), c.force.end()));

  const cal::LegEstimate& used = c.estimate(c.chosen);
  auto residuals = std::make_shared<plot::LinePlot>();
  residuals->title = QStringLiteral("Residuals of the chosen estimate (") + QString::fromStdString(c.chosen) + QStringLiteral(")");
  residuals->x.label = fit->x.label;
  residuals->y.label = QStringLiteral("measured − fitted force (N)");
  std::vector<double> residual(used.fit.residuals.data(), used.fit.residuals.data() + used.fit.residuals.size());
  residuals->series.push_back(
      detail::makeSeries(QString(), c.displacement, residual, plot::seriesColour(0), plot::Series::Style::Markers));
  plot::Series zero = detail::makeSeries(QString(), {0.0, 1.05 * dMax}, {0.0, 0.0}, QColor(150, 150, 150));
  zero.width = 1.0;
  residuals->series.push_back(zero);
  residuals->x.min = fit->x.min;
  residuals->x.max = fit->x.max;
  residuals->legend = false;

  QString chosenNote = QStringLiteral("The model uses the '");
  chosenNote += QString::fromStdString(c.chosen);
  chosenNote += QStringLiteral("' estimate: ");
  chosenNote += QString::fromStdString(c.reason);
  d.notes << chosenNote;
  QString incremental = QStringLiteral("Incremental stiffness between loads (N/m):");
  for (const cal::IncrementalStiffness& s : c.incremental) {
    incremental += QLatin1Char(' ');
    incremental += QString::number(s.stiffness, 'g', 4);
  }
  d.notes << incremental;
  for (const std::string& w : c.warnings) {
    QString warning = QStringLiteral("warning: ");
    warning += QString::fromStdString(w);
    d.notes << warning;
  }
  d.fit = fit;
  d.residuals = residuals;
  return d;
}

}  // namespace spud::gui
