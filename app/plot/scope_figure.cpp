#include "app/plot/scope_figure.h"

#include <cmath>

#include "app/plot/line_plot.h"

namespace spud::plot {

std::vector<std::size_t> clippedIndices(const acq::ScopeChannel& ch, const ScopeFigureOptions& o, std::size_t limit) {
  std::vector<std::size_t> idx;
  for (std::size_t i = 0; i < ch.values.size() && idx.size() < limit; ++i) {
    const double v = ch.values[i];
    if (std::isinf(v) || (o.railLow && v <= *o.railLow) || (o.railHigh && v >= *o.railHigh)) idx.push_back(i);
  }
  return idx;
}

std::shared_ptr<FigureGrid> makeScopeFigure(const acq::ScopeRecord& rec, const ScopeFigureOptions& o) {
  auto grid = std::make_shared<FigureGrid>();
  const double dt = rec.sampleInterval;
  grid->title = QString("%1: %2%3, %4 channel(s), %5 samples%6")
                    .arg(QString::fromStdString(rec.source), QString::fromStdString(acq::formatName(rec.format)),
                         rec.model.empty() ? QString() : QString(" %1").arg(QString::fromStdString(rec.model)))
                    .arg(rec.channels.size())
                    .arg(rec.samples())
                    .arg(std::isfinite(dt) ? QString(", %1 kS/s").arg(1e-3 / dt, 0, 'g', 4) : QString(", no time base"));
  grid->columns = 1;
  const int n = static_cast<int>(rec.channels.size());
  grid->cellSize = QSize(1000, n > 4 ? 200 : 260);
  std::vector<double> t(rec.samples());
  for (std::size_t i = 0; i < t.size(); ++i) t[i] = std::isfinite(dt) || !rec.time.empty() ? rec.timeAt(i) : double(i);
  for (const acq::ScopeChannel& ch : rec.channels) {
    auto plot = std::make_shared<LinePlot>();
    QString what;
    for (const ChannelSpec& c : o.channelMap)
      if (c.channel == ch.name) what = QString(" - %1").arg(QString::fromStdString(c.quantity));
    plot->title = QString("%1%2").arg(QString::fromStdString(ch.name), what);
    plot->x = {std::isfinite(dt) || !rec.time.empty() ? "time (s)" : "sample", false, {}, {}};
    plot->y = {QString("%1 (%2)").arg(QString::fromStdString(ch.name), QString::fromStdString(ch.unit)), false, {}, {}};
    Series s;
    s.x = t;
    s.y = ch.values;
    s.width = 1.0;
    s.highlight = clippedIndices(ch, o);
    QStringList notes;
    const std::size_t clipped = std::max(ch.clippedSamples, s.highlight.size());
    if (clipped > 0)
      notes << QString("%1 clipped sample(s), first at %2 s").arg(clipped).arg(rec.timeAt(s.highlight.empty() ? ch.firstClippedSample : s.highlight.front()), 0, 'g', 4);
    if (ch.invalidSamples > 0) notes << QString("%1 empty/invalid sample(s)").arg(ch.invalidSamples);
    plot->note = notes.join("; ");
    plot->legend = false;
    // Clipped samples sit at the rails: show the rails as reference lines.
    for (const auto& rail : {o.railLow, o.railHigh})
      if (rail && !t.empty()) {
        Series r;
        r.x = {t.front(), t.back()};
        r.y = {*rail, *rail};
        r.colour = QColor(213, 0, 0, 150);
        r.pen = Qt::DashLine;
        r.width = 1.0;
        plot->series.push_back(std::move(r));
      }
    plot->series.insert(plot->series.begin(), std::move(s));
    grid->cells.push_back(plot);
  }
  return grid;
}

}  // namespace spud::plot
