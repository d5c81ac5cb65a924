// The spring-support table as `spudlab-cli calibrate springs` fits it (thesis 5.2.1,
// eq. 5.1): moment against plate rotation per support, M = K theta.
#include <algorithm>
#include <memory>
#include <numeric>

#include "app/gui/static_fit_display.h"
#include "app/plot/line_plot.h"
#include "app/plot/plot_style.h"
#include "calibration/static/spring_calibration.h"
#include "calibration/static/springs_csv.h"

namespace spud::gui {

namespace {

// The points of (x, y) sorted by x, so that a fitted curve through them is one line.
std::pair<std::vector<double>, std::vector<double>> sortedByX(std::vector<double> x, std::vector<double> y) {
  std::vector<std::size_t> order(x.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return x[a] < x[b]; });
  std::vector<double> xs, ys;
  for (std::size_t i : order) xs.push_back(x[i]), ys.push_back(y[i]);
  return {xs, ys};
}

}  // namespace

StaticFitDisplay springFitDisplay(const cal::CsvTable& table, double halfPlateLength) {
  cal::SpringCalibrationOptions o;
  o.halfLength = halfPlateLength;
  const auto supports = cal::calibrateSprings(cal::readSpringsCsv(table), o, table.name());

  auto fit = std::make_shared<plot::LinePlot>();
  fit->title = QStringLiteral("Spring supports: measured moment (dots) against plate rotation, fits M = K θ (lines)");
  fit->x.label = QStringLiteral("plate rotation θ (rad)");
  fit->y.label = QStringLiteral("moment M (N m)");
  auto residuals = std::make_shared<plot::LinePlot>();
  residuals->title = QStringLiteral("Residuals of the fits (colours as above)");
  residuals->legend = false;
  residuals->x.label = fit->x.label;
  residuals->y.label = QStringLiteral("measured − fitted moment (N m)");

  StaticFitDisplay d;
  d.columns = {QStringLiteral("support"),         QStringLiteral("K (N m/rad)"),        QStringLiteral("standard error (N m/rad)"),
               QStringLiteral("95% ± (N m/rad)"), QStringLiteral("mean of steps (N m/rad)"), QStringLiteral("its SE (N m/rad)"),
               QStringLiteral("residual σ (N m)"), QStringLiteral("lack of fit")};
  double thetaMax = 0.0, momentMax = 0.0;
  for (std::size_t k = 0; k < supports.size(); ++k) {
    const cal::SupportCalibration& c = supports[k];
    const QString name = QString::fromStdString(c.name);
    const QColor colour = plot::seriesColour(static_cast<int>(k));
    std::vector<double> theta, moment, fitted, residual;
    for (std::size_t i = 0; i < c.steps.size(); ++i) {
      theta.push_back(c.steps[i].rotation);
      moment.push_back(c.steps[i].moment);
      fitted.push_back(c.fit.fitted[static_cast<Eigen::Index>(i)]);
      residual.push_back(c.fit.residuals[static_cast<Eigen::Index>(i)]);
      thetaMax = std::max(thetaMax, c.steps[i].rotation);
      momentMax = std::max(momentMax, c.steps[i].moment);
    }
    // Only the lines are in the legend (one entry per support): the title says what the dots are.
    fit->series.push_back(detail::makeSeries(QString(), theta, moment, colour, plot::Series::Style::Markers));
    // The fitted curve from the unloaded state (theta = 0, where the model is its offset b).
    auto [xs, ys] = sortedByX(theta, fitted);
    xs.insert(xs.begin(), 0.0);
    ys.insert(ys.begin(), c.fit.offset.value);
    fit->series.push_back(detail::makeSeries(QStringLiteral("support ") + name, xs, ys, colour));
    plot::Series res = detail::makeSeries(name, theta, residual, colour, plot::Series::Style::LineAndMarkers);
    res.pen = Qt::DotLine;
    residuals->series.push_back(res);

    d.rows.push_back({{name}, detail::numberCell(c.fit.slope.value), detail::numberCell(c.fit.slope.stdError, 4),
                      detail::numberCell(c.fit.slope.halfWidth, 4), detail::numberCell(c.meanK), detail::numberCell(c.meanKStdError, 4),
                      detail::numberCell(c.fit.residualSigma, 4),
                      {detail::lackOfFitText(c.lackOfFit.available, c.lackOfFit.p, c.lackOfFit.verdict)}});
    QString note = name;
    note += QStringLiteral(": ");
    note += QString::fromStdString(c.lackOfFit.verdict);
    d.notes << note;
    for (const std::string& w : c.warnings) {
      QString warning = QStringLiteral("warning: ");
      warning += QString::fromStdString(w);
      d.notes << warning;
    }
  }
  detail::originAxes(*fit, thetaMax, momentMax);
  // The zero line the residuals scatter about.
  plot::Series zero = detail::makeSeries(QString(), {0.0, 1.05 * thetaMax}, {0.0, 0.0}, QColor(150, 150, 150));
  residuals->x.min = fit->x.min;
  residuals->x.max = fit->x.max;
  zero.width = 1.0;
  residuals->series.push_back(zero);
  d.fit = fit;
  d.residuals = residuals;
  return d;
}

}  // namespace spud::gui
