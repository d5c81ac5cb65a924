#pragma once
// What the calibration page shows of one static-test table (springs.csv or legs.csv):
// the fit `spudlab-cli calibrate springs|legs` computes on it, as two figures (the
// measured points with the fitted line, and the residuals) and a table of the estimates
// with their standard errors. Built without widgets, so that the page only displays it.
#include <QString>
#include <QStringList>
#include <limits>
#include <vector>

#include "app/plot/figure.h"
#include "app/plot/line_plot.h"
#include "calibration/static/csv_table.h"

namespace spud::gui {

enum class StaticTest { Springs, Legs };

struct EstimateCell {
  QString text;
  double value = std::numeric_limits<double>::quiet_NaN();  // the number shown, unrounded (NaN: text only)
};

struct StaticFitDisplay {
  plot::FigurePtr fit, residuals;
  QStringList columns;                          // of the estimates table, with SI units
  std::vector<std::vector<EstimateCell>> rows;  // one per support / per estimate
  QStringList notes;                            // chosen estimate and why, lack of fit, warnings
};

// The fit of `table` exactly as the CLI computes it with the session's settings (the
// campaign's `calibrate springs FILE --half-length L` and `calibrate legs FILE --gravity
// G`). Throws the readers' and fits' spud::InputError, which name file, line and column.
StaticFitDisplay springFitDisplay(const cal::CsvTable& table, double halfPlateLength);
StaticFitDisplay legFitDisplay(const cal::CsvTable& table, double gravity);

// Helpers shared by the two displays.
namespace detail {
// A cell showing `value` with `digits` significant digits.
EstimateCell numberCell(double value, int digits = 6);
// A curve of `colour` in `style`.
plot::Series makeSeries(const QString& name, std::vector<double> x, std::vector<double> y, const QColor& colour,
                        plot::Series::Style style = plot::Series::Style::Line);
// Axes from the origin (where a line through it starts) to a little beyond the data, with
// room above the data for the legend box in the top right corner.
void originAxes(plot::LinePlot& fig, double xMax, double yMax);
// "p = 0.42: <verdict>" or the verdict alone when no test was possible.
QString lackOfFitText(bool available, double p, const std::string& verdict);
}  // namespace detail

}  // namespace spud::gui
