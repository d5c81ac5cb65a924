#include "app/gui/impact_panel.h"

#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QListWidget>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>
#include <cmath>
#include <exception>

#include "app/gui/background_job.h"
#include "app/gui/plot_widget.h"
#include "app/gui/status_text.h"
#include "app/plot/line_plot.h"
#include "calibration/impact/scope_impact_record.h"
#include "calibration/impact/session_peak_hints.h"

namespace spud::gui {

namespace {

// Every record together, as the CLI analyses them, then each record on its own.
std::vector<ImpactPanel::Entry> analyse(const Session& s, JobContext& ctx) {
  std::vector<cal::ImpactRecord> records;
  std::vector<std::vector<std::string>> importWarnings;
  const std::size_t n = s.impactTests.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (ctx.cancelled()) return {};
    ctx.report(static_cast<double>(i) / static_cast<double>(n + 1), QString::fromStdString(s.impactTests[i].record));
    std::string field = "impact_tests[";
    field += std::to_string(i);
    field += "].record";
    importWarnings.emplace_back();
    records.push_back(cal::importImpactRecord(s.resolve(s.impactTests[i].record, field), s.impactTests[i].channels, "",
                                              importWarnings.back()));
  }
  const std::vector<double> hints = cal::sessionPeakHints(s);
  auto entry = [&hints](QString label, const std::vector<cal::ImpactRecord>& use, const std::vector<std::string>& warnings) {
    ImpactPanel::Entry e;
    e.label = std::move(label);
    try {
      cal::ImpactOptions o;
      o.peakHintsHz = hints;  // the technician's picks, as every other consumer uses them
      e.summary = cal::analyseImpacts(use, o);
      e.summary->warnings.insert(e.summary->warnings.begin(), warnings.begin(), warnings.end());
    } catch (const std::exception& ex) {
      e.error = QString::fromStdString(ex.what());
    }
    return e;
  };
  std::vector<std::string> all;
  for (const auto& w : importWarnings) all.insert(all.end(), w.begin(), w.end());
  std::vector<ImpactPanel::Entry> out;
  out.push_back(entry(QObject::tr("All records (as spudlab-cli impact --session)"), records, all));
  for (std::size_t i = 0; i < n; ++i) {
    QString label = QString::fromStdString(records[i].source);
    label += QStringLiteral(" (");
    for (std::size_t c = 0; c < records[i].channelNames.size(); ++c) {
      if (c) label += QStringLiteral(", ");
      label += QString::fromStdString(records[i].channelNames[c]);
    }
    label += QStringLiteral(")");
    out.push_back(entry(label, {records[i]}, importWarnings[i]));
  }
  ctx.report(1.0, QObject::tr("analysed"));
  return out;
}

plot::FigurePtr spectrumFigure(const ImpactPanel::Entry& e) {
  const cal::ImpactSummary& s = *e.summary;
  auto fig = std::make_shared<plot::LinePlot>();
  fig->title = e.label.section(QStringLiteral(" ("), 0, 0);
  fig->title += QObject::tr(": spectrum averaged over %1 hit(s) and the channels").arg(s.hits.size());
  fig->legend = false;  // one curve; a legend box would hide the highest peak's marker
  fig->note = QObject::tr("circled: the picked peaks; click near a peak to move it there");
  fig->x.label = QStringLiteral("frequency (Hz)");
  fig->x.log = true;
  fig->x.max = 0.45 * s.sampleRate;  // the peak search band's top
  fig->y.label = QStringLiteral("√(mean |X|²) (record units)");
  fig->y.log = true;
  plot::Series spectrum;
  spectrum.name = QObject::tr("averaged spectrum");
  // Line 0 (0 Hz) has no place on a log axis.
  for (Eigen::Index k = 1; k < s.averagedPower.size(); ++k) {
    spectrum.x.push_back(s.frequency[k]);
    spectrum.y.push_back(std::sqrt(s.averagedPower[k]));
  }
  fig->x.min = 1.0;  // the peak search band's bottom (ImpactOptions::minFrequency)
  for (const cal::ModeEstimate& m : s.modes) {
    const long k = std::lround(m.quadraticFrequency / s.lineSpacing) - 1;  // the spectrum's line
    if (k >= 0 && k < static_cast<long>(spectrum.x.size())) spectrum.highlight.push_back(static_cast<std::size_t>(k));
  }
  fig->series.push_back(std::move(spectrum));
  return fig;
}

}  // namespace

ImpactPanel::ImpactPanel(QWidget* parent) : QWidget(parent) {
  job_ = new BackgroundJob(this);
  status_ = new QLabel;
  status_->setObjectName("impactStatus");
  status_->setWordWrap(true);
  records_ = new QListWidget;
  records_->setObjectName("impactRecords");
  records_->setMaximumWidth(360);
  spectrum_ = new PlotWidget;
  spectrum_->setObjectName("impactSpectrum");
  peaks_ = new QTableWidget(0, 7);
  peaks_->setObjectName("impactPeaks");
  peaks_->setHorizontalHeaderLabels({tr("peak"), tr("natural frequency (Hz)"), tr("its SE (Hz)"), tr("damping ratio ζ (–)"),
                                     tr("ζ SE (–)"), tr("half-power ζ (–)"), tr("spectrum peak (Hz)")});
  peaks_->horizontalHeaderItem(1)->setToolTip(tr("Single-mode fit of each hit's spectra, mean over the hits"));
  peaks_->horizontalHeaderItem(2)->setToolTip(tr("Standard error of that mean over the hits (the fit's own with one hit)"));
  peaks_->horizontalHeaderItem(3)->setToolTip(tr("Viscous damping ratio from the fit, corrected for the exponential window"));
  peaks_->horizontalHeaderItem(5)->setToolTip(tr("From the −3 dB bandwidth of the averaged spectrum, window-corrected"));
  peaks_->horizontalHeaderItem(6)->setToolTip(tr("Log-parabola peak of the averaged spectrum (the damped peak)"));
  peaks_->horizontalHeader()->setStretchLastSection(true);
  peaks_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  peaks_->verticalHeader()->hide();
  warnings_ = new QLabel;
  warnings_->setWordWrap(true);
  auto* automatic = new QPushButton(tr("Automatic peaks"));
  automatic->setToolTip(tr("Forget the peaks picked by hand: the analysis searches them itself"));
  connect(automatic, &QPushButton::clicked, this, [this] { emit peakHintsChosen({}, tr("Automatic impact peaks")); });
  // Press and release at the same place: a click (the nearest pick moves there); apart: a
  // drag (the pick nearest to where it started moves to where it ended).
  auto hzAt = [this](const QPointF& at) {
    const auto* fig = dynamic_cast<const plot::LinePlot*>(spectrum_->figure().get());
    return fig ? fig->xAt(QRectF(spectrum_->rect()), at.x()) : 0.0;
  };
  connect(spectrum_, &PlotWidget::clicked, this, [this, hzAt](const QPointF& at) { pressedHz_ = hzAt(at); });
  connect(spectrum_, &PlotWidget::released, this, [this, hzAt](const QPointF& at) {
    const double hz = hzAt(at);
    if (!(pressedHz_ > 0.0 && hz > 0.0)) return;
    if (std::abs(std::log(hz / pressedHz_)) < 0.005) pickPeakAt(hz);
    else movePeak(pressedHz_, hz);
    pressedHz_ = 0.0;
  });

  auto* right = new QSplitter(Qt::Vertical);
  right->addWidget(spectrum_);
  auto* below = new QWidget;
  auto* belowL = new QVBoxLayout(below);
  belowL->setContentsMargins(0, 0, 0, 0);
  belowL->addWidget(peaks_);
  belowL->addWidget(warnings_);
  belowL->addWidget(automatic, 0, Qt::AlignLeft);
  right->addWidget(below);
  right->setStretchFactor(0, 3);
  right->setStretchFactor(1, 1);
  auto* listBox = new QGroupBox(tr("Impact records"));
  (new QVBoxLayout(listBox))->addWidget(records_);
  auto* body = new QHBoxLayout;
  body->addWidget(listBox);
  body->addWidget(right, 1);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(status_);
  layout->addLayout(body, 1);

  connect(records_, &QListWidget::currentRowChanged, this, &ImpactPanel::showEntry);
  connect(job_, &BackgroundJob::progress, this, [this](double, const QString& t) { status_->setText(tr("Reading %1…").arg(t)); });
  connect(job_, &BackgroundJob::finished, this, [this] {
    if (queued_) {  // the session changed meanwhile: its records, not these
      const Session s = std::move(*queued_);
      queued_.reset();
      showSession(s);
      return;
    }
    entries_ = std::move(*pending_);
    records_->clear();
    for (const Entry& e : entries_) records_->addItem(e.label);
    status_->setText(tr("%1 impact record(s) analysed with the options of spudlab-cli impact.").arg(entries_.size() - 1));
    selectEntry(0);
    emit analysed(entries_.front().summary.has_value());
  });
  connect(job_, &BackgroundJob::failed, this, [this](const QString& m) {
    if (queued_) {
      const Session s = std::move(*queued_);
      queued_.reset();
      showSession(s);
      return;
    }
    showPlaceholder(m);
    status_->setText(errorHtml(m));
    emit analysed(false);
  });
  showPlaceholder(placeholderText());
}

QString ImpactPanel::statusText() const { return status_->text(); }

QString ImpactPanel::placeholderText() const {
  return tr("This session has no impact tests (impact_tests in session.json): no natural frequencies or damping "
            "ratios to show.");
}

void ImpactPanel::showSession(const Session& s) {
  try {
    sessionHints_ = cal::sessionPeakHints(s);
  } catch (const std::exception&) {
    sessionHints_.clear();  // the analysis reports the bad field
  }
  if (job_->running()) {
    queued_ = s;
    return;
  }
  showPlaceholder(s.impactTests.empty() ? placeholderText() : tr("Analysing the impact records…"));
  if (s.impactTests.empty()) return;
  pending_ = std::make_shared<std::vector<Entry>>();
  auto out = pending_;
  job_->start(tr("Impact analysis"), [s, out](JobContext& ctx) { *out = analyse(s, ctx); });
}

bool ImpactPanel::pickPeakAt(double hz) { return movePeak(hz, hz); }

bool ImpactPanel::movePeak(double fromHz, double hz) {
  if (!(fromHz > 0.0) || shown_ < 0 || shown_ >= static_cast<int>(entries_.size()) || !entries_[shown_].summary || !(hz > 0.0)) return false;
  // The session's picks when it has them (a pick stays where the technician put it), else
  // the peaks the search found.
  std::vector<double> hints = sessionHints_;
  if (hints.empty())
    for (const cal::ModeEstimate& m : entries_[shown_].summary->modes) hints.push_back(m.quadraticFrequency);
  if (hints.empty()) return false;
  std::size_t nearest = 0;
  for (std::size_t k = 1; k < hints.size(); ++k)
    if (std::abs(std::log(hints[k] / fromHz)) < std::abs(std::log(hints[nearest] / fromHz))) nearest = k;
  const QString what = tr("Move impact peak %1 from %2 Hz to %3 Hz").arg(nearest + 1).arg(hints[nearest], 0, 'f', 3).arg(hz, 0, 'f', 3);
  hints[nearest] = hz;
  emit peakHintsChosen(hints, what);
  return true;
}

void ImpactPanel::selectEntry(int index) {
  if (index >= 0 && index < records_->count()) records_->setCurrentRow(index);
}

void ImpactPanel::showEntry(int index) {
  peaks_->setRowCount(0);
  warnings_->clear();
  shown_ = index;
  if (index < 0 || index >= static_cast<int>(entries_.size())) return;
  const Entry& e = entries_[static_cast<std::size_t>(index)];
  if (!e.summary) {
    spectrum_->setFigure(nullptr);
    spectrum_->setPlaceholder(e.error);
    warnings_->setText(errorHtml(e.error));
    return;
  }
  spectrum_->setFigure(spectrumFigure(e));
  const auto& modes = e.summary->modes;
  peaks_->setRowCount(static_cast<int>(modes.size()));
  for (int r = 0; r < peaks_->rowCount(); ++r) {
    const cal::ModeEstimate& m = modes[static_cast<std::size_t>(r)];
    const double values[] = {static_cast<double>(r + 1), m.frequency, m.uncertainty, m.dampingRatio, m.dampingUncertainty,
                             m.halfPowerDampingRatio, m.quadraticFrequency};
    for (int c = 0; c < 7; ++c) {
      const bool measurable = !(c == 5 && values[c] < 0);  // a negative half-power ratio: not measurable
      auto* item = new QTableWidgetItem(measurable ? QString::number(values[c], 'g', c == 0 ? 3 : 7) : tr("not measurable"));
      item->setData(Qt::UserRole, values[c]);
      peaks_->setItem(r, c, item);
    }
  }
  peaks_->resizeColumnsToContents();
  QStringList w;
  for (const std::string& s : e.summary->warnings) w << QString::fromStdString(s);
  warnings_->setText(w.join(QLatin1Char('\n')));
}

void ImpactPanel::showPlaceholder(const QString& text) {
  entries_.clear();
  records_->clear();
  peaks_->setRowCount(0);
  warnings_->clear();
  status_->setText(text);
  spectrum_->setFigure(nullptr);
  spectrum_->setPlaceholder(text);
}

}  // namespace spud::gui
