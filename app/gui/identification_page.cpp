#include "app/gui/identification_page.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QListWidget>
#include <QProgressBar>
#include <QPushButton>
#include <QShortcut>
#include <QSpinBox>
#include <QTableWidget>
#include <QThread>
#include <QTimer>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <map>

#include "app/gui/background_job.h"
#include "app/gui/optimizer_choice.h"
#include "app/gui/palette.h"
#include "app/gui/plot_widget.h"
#include "app/gui/session_document.h"
#include "core/util/error.h"

namespace spud::gui {
namespace {

QString duration(double seconds) {
  const long s = std::lround(seconds);
  if (s < 60) return QString("%1 s").arg(s);
  return QString("%1 min %2 s").arg(s / 60).arg(s % 60, 2, 10, QChar('0'));
}

QSpinBox* spin(int lo, int hi, int value, const QString& tip) {
  auto* b = new QSpinBox;
  b->setRange(lo, hi);
  b->setValue(value);
  b->setToolTip(tip);
  return b;
}

}  // namespace

IdentificationPage::IdentificationPage(SessionDocument* doc, QWidget* parent)
    : QWidget(parent), doc_(doc), mailbox_(std::make_shared<IdentificationProgress>()) {
  job_ = new BackgroundJob(this);
  timer_ = new QTimer(this);
  timer_->setInterval(100);  // redraw at 10 Hz, whatever the search's pace
  connect(timer_, &QTimer::timeout, this, &IdentificationPage::pollProgress);

  time_ = new QCheckBox(tr("Time domain (eq. 3.5)"));
  time_->setChecked(true);
  time_->setToolTip(tr("Band-filtered accelerations of the internal sensors, simulated from the measured interface motion"));
  frequency_ = new QCheckBox(tr("Frequency domain (eq. 4.1)"));
  frequency_->setChecked(true);
  frequency_->setToolTip(tr("PSD and cross-PSD matrices of the internal sensors on the band lines (0.122 Hz at 2 kS/s)"));
  records_ = new QListWidget;
  records_->setObjectName("identificationRecords");
  records_->setToolTip(tr("Shaker records to identify, one after the other"));
  unknowns_ = new QTableWidget(0, 3);
  unknowns_->setObjectName("identificationUnknowns");
  unknowns_->setHorizontalHeaderLabels({tr("Unknown"), tr("Min"), tr("Max")});
  unknowns_->horizontalHeader()->setStretchLastSection(true);
  unknowns_->verticalHeader()->hide();
  unknowns_->setToolTip(tr("Checked: searched between min and max (SI: N m/rad, 1/s, s); unchecked: held at the rig's value"));
  unknowns_->setMaximumHeight(110);
  auto band = [](double v) {
    auto* b = new QDoubleSpinBox;
    b->setRange(0.0, 1e5);
    b->setDecimals(1);
    b->setSuffix(" Hz");
    b->setValue(v);
    return b;
  };
  bandLow_ = band(200.0);
  bandHigh_ = band(500.0);
  auto seconds = [](const QString& tip) {
    auto* b = new QDoubleSpinBox;
    b->setRange(0.0, 1e4);
    b->setDecimals(3);
    b->setSingleStep(0.1);
    b->setSuffix(" s");
    b->setToolTip(tip);
    return b;
  };
  const QString quietTip = tr("A stretch of every record with the shaker off (from the record's first sample): each channel's noise "
                              "is measured there; the frequency domain takes it off the spectra and both domains weight their "
                              "residual by it. The same begin and end: none");
  quietBegin_ = seconds(quietTip);
  quietBegin_->setObjectName("quietWindowBegin");
  quietEnd_ = seconds(quietTip);
  quietEnd_->setObjectName("quietWindowEnd");
  bandLow_->setToolTip(tr("Lower edge of the band fitted (both domains)"));
  bandHigh_->setToolTip(tr("Upper edge of the band fitted (both domains)"));
  optimizer_ = makeOptimizerChoice("identificationOptimizer");
  pool_ = new QCheckBox(tr("Fit the records together"));
  pool_->setObjectName("identificationPool");
  pool_->setToolTip(tr("One support_kr for all chosen records: the frequency domain averages their spectra (about the time of "
                       "one record's fit), the time domain sums their eq. 3.5 terms"));
  runs_ = spin(1, 100, 15, tr("SSRM runs of iGAMAS per record (the study: 15)"));
  generations_ = spin(1, 1000, 100, tr("Generations per run (the study: 100; 30 individuals each)"));
  seed_ = spin(0, 1 << 30, 1, tr("Seed of the genetic search: the same seed gives the same numbers"));
  const int cores = std::max(1, QThread::idealThreadCount());
  jobs_ = spin(1, cores, cores, tr("Records identified at once, sharing the cores (at most the cores); each record's result is the same whatever the count"));
  run_ = new QPushButton(tr("Identify"));
  run_->setObjectName("runIdentification");
  run_->setToolTip(tr("Start the identification (Ctrl+Return)"));
  run_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Return));
  cancel_ = new QPushButton(tr("Cancel"));
  cancel_->setObjectName("cancelIdentification");
  cancel_->setToolTip(tr("Stop within one generation; finished records are kept (Esc)"));
  cancel_->setShortcut(QKeySequence(Qt::Key_Escape));
  cancel_->setEnabled(false);
  progress_ = new QProgressBar;
  progress_->setRange(0, 1000);
  progress_->setValue(0);
  eta_ = new QLabel;
  status_ = new QLabel(tr("Identifies support_kr and the Rayleigh damping of the instrumented leg."));
  status_->setWordWrap(true);
  status_->setTextFormat(Qt::PlainText);  // core messages may hold '<'

  auto* domains = new QGroupBox(tr("Domains"));
  auto* dl = new QVBoxLayout(domains);
  dl->addWidget(time_);
  dl->addWidget(frequency_);
  auto* problem = new QGroupBox(tr("Unknowns, band, quiet window (saved)"));
  auto* pl = new QVBoxLayout(problem);
  pl->addWidget(unknowns_);
  // "Band [low] to [high]", "Quiet [begin] to [end]".
  auto rangeRow = [this](const QString& name, QWidget* from, QWidget* to) {
    auto* row = new QHBoxLayout;
    row->addWidget(new QLabel(name));
    row->addWidget(from);
    row->addWidget(new QLabel(tr("to")));
    row->addWidget(to);
    return row;
  };
  pl->addLayout(rangeRow(tr("Band"), bandLow_, bandHigh_));
  pl->addLayout(rangeRow(tr("Quiet"), quietBegin_, quietEnd_));
  auto* budget = new QGroupBox(tr("Search"));
  auto* form = new QFormLayout(budget);
  form->addRow(tr("Optimizer"), optimizer_);
  form->addRow(pool_);
  form->addRow(tr("Runs"), runs_);
  form->addRow(tr("Generations"), generations_);
  form->addRow(tr("Seed"), seed_);
  form->addRow(tr("Threads"), jobs_);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(run_);
  buttons->addWidget(cancel_);
  auto* left = new QVBoxLayout;
  left->addWidget(domains);
  left->addWidget(new QLabel(tr("Records")));
  left->addWidget(records_, 1);
  left->addWidget(problem);
  left->addWidget(budget);
  left->addLayout(buttons);
  left->addWidget(progress_);
  left->addWidget(eta_);
  left->addWidget(status_);
  auto* leftBox = new QWidget;
  leftBox->setLayout(left);
  // A fixed width: the changing progress texts must not re-lay out (and repaint) the plots.
  leftBox->setFixedWidth(300);

  fitness_ = new PlotWidget;
  fitness_->setObjectName("fitnessPlot");
  fitness_->setPlaceholder(tr("Fitness per generation appears here during a run."));
  parameters_ = new PlotWidget;
  parameters_->setObjectName("parameterPlot");
  parameters_->setPlaceholder(tr("Each unknown's best value and its SSRM search limits."));
  overlay_ = new PlotWidget;
  overlay_->setObjectName("overlayPlot");
  overlay_->setPlaceholder(tr("Measured response against the one simulated with the current best."));
  table_ = new QTableWidget(0, 9);
  table_->setObjectName("identificationResults");
  table_->setHorizontalHeaderLabels({tr("Record"), tr("Domain"), tr("support_kr (N m/rad)"), tr("SE (N m/rad)"),
                                     tr("α (1/s)"), tr("β (s)"), tr("Fitness"), tr("Evaluations"), tr("At bound")});
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  summary_ = new QLabel;
  summary_->setObjectName("identificationSummary");
  summary_->setWordWrap(true);
  summary_->setTextFormat(Qt::RichText);
  keepUndamaged_ = new QPushButton(tr("Keep as undamaged state"));
  keepUndamaged_->setObjectName("keepUndamaged");
  keepUndamaged_->setToolTip(tr("Damage detection: these results' mean parameters become the undamaged state. Open the damaged "
                                "state's session and identify: the search starts there and the summary gives the damage"));
  keepUndamaged_->setEnabled(false);
  forgetUndamaged_ = new QPushButton(tr("Forget it"));
  forgetUndamaged_->setToolTip(tr("Identify without an undamaged state"));
  undamagedLabel_ = new QLabel;
  undamagedLabel_->setObjectName("undamagedState");
  auto* damageRow = new QHBoxLayout;
  damageRow->addWidget(keepUndamaged_);
  damageRow->addWidget(forgetUndamaged_);
  damageRow->addWidget(undamagedLabel_, 1);
  auto* results = new QVBoxLayout;
  results->addWidget(table_, 1);
  results->addWidget(summary_);
  results->addLayout(damageRow);
  auto* resultsBox = new QWidget;
  resultsBox->setLayout(results);

  auto* grid = new QGridLayout;
  grid->addWidget(fitness_, 0, 0);
  grid->addWidget(parameters_, 0, 1, 2, 1);
  grid->addWidget(overlay_, 1, 0);
  grid->addWidget(resultsBox, 2, 0, 1, 2);
  grid->setRowStretch(0, 2);
  grid->setRowStretch(1, 2);
  grid->setRowStretch(2, 2);
  auto* layout = new QHBoxLayout(this);
  layout->addWidget(leftBox);
  layout->addLayout(grid, 1);

  connect(run_, &QPushButton::clicked, this, &IdentificationPage::start);
  connect(keepUndamaged_, &QPushButton::clicked, this, &IdentificationPage::keepAsUndamaged);
  connect(forgetUndamaged_, &QPushButton::clicked, this, &IdentificationPage::forgetUndamaged);
  connect(cancel_, &QPushButton::clicked, this, &IdentificationPage::cancel);
  connect(doc_, &SessionDocument::sessionReplaced, this, [this] {
    cancel();  // the run's copy belongs to the session that was replaced
    lastBounds_.clear();
    reloadRecords();
    reloadProblem();
  });
  connect(doc_, &SessionDocument::identificationChanged, this, &IdentificationPage::reloadProblem);
  connect(doc_, &SessionDocument::dynamicTestsChanged, this, &IdentificationPage::reloadRecords);
  connect(unknowns_, &QTableWidget::cellChanged, this, &IdentificationPage::onProblemCellChanged);
  for (QDoubleSpinBox* b : {bandLow_, bandHigh_})
    connect(b, &QDoubleSpinBox::editingFinished, this, [this] {
      if (!loadingProblem_) setBand(bandLow_->value(), bandHigh_->value());
    });
  for (QDoubleSpinBox* b : {quietBegin_, quietEnd_})
    connect(b, &QDoubleSpinBox::editingFinished, this, [this] {
      if (!loadingProblem_) setNoiseWindow(quietBegin_->value(), quietEnd_->value());
    });
  connect(job_, &BackgroundJob::finished, this, [this] { endRun(true, tr("Identification finished.")); });
  connect(job_, &BackgroundJob::failed, this, [this](const QString& m) { endRun(false, m); });
  reloadRecords();
  reloadProblem();
  showUndamaged();
}

namespace {

const char* const kUnknownNames[] = {"support_kr", "alpha", "beta"};

// Bounds offered when an unknown is switched on that the session did not search: the
// issue's half to double of the rig's value, from 0 for the damping coefficients.
std::pair<double, double> defaultBounds(const std::string& name, const Session& s) {
  const SubstructureSpec& ss = s.identification->substructure;
  if (name == "support_kr") {
    const double kr = s.rig.legs[static_cast<size_t>(ss.leg)].support.kr.value_or(500.0);
    return {0.5 * kr, 2.0 * kr};
  }
  const bool rayleigh = s.rig.damping.type == DampingSpec::Type::Rayleigh;
  if (name == "alpha") return {0.0, rayleigh && s.rig.damping.alpha > 0 ? 2.0 * s.rig.damping.alpha : 20.0};
  return {0.0, rayleigh && s.rig.damping.beta > 0 ? 2.0 * s.rig.damping.beta : 2e-5};
}

}  // namespace

void IdentificationPage::reloadProblem() {
  loadingProblem_ = true;
  const Session& s = doc_->session();
  const bool has = s.identification.has_value();
  unknowns_->setEnabled(has);
  for (QDoubleSpinBox* b : {bandLow_, bandHigh_, quietBegin_, quietEnd_}) b->setEnabled(has);
  unknowns_->setRowCount(has ? static_cast<int>(std::size(kUnknownNames)) : 0);
  if (has) {
    for (int r = 0; r < unknowns_->rowCount(); ++r) {
      const std::string name = kUnknownNames[r];
      const auto it = std::find_if(s.identification->unknowns.begin(), s.identification->unknowns.end(),
                                   [&](const UnknownBounds& u) { return u.name == name; });
      const bool searched = it != s.identification->unknowns.end();
      std::pair<double, double> b = searched ? std::pair{it->min, it->max} : defaultBounds(name, s);
      if (!searched && lastBounds_.count(name)) b = lastBounds_[name];
      auto* n = new QTableWidgetItem(QString::fromStdString(name));
      n->setFlags(Qt::ItemIsEnabled | Qt::ItemIsUserCheckable);
      n->setCheckState(searched ? Qt::Checked : Qt::Unchecked);
      unknowns_->setItem(r, 0, n);
      unknowns_->setItem(r, 1, new QTableWidgetItem(QString::number(b.first, 'g', 6)));
      unknowns_->setItem(r, 2, new QTableWidgetItem(QString::number(b.second, 'g', 6)));
    }
    bandLow_->setValue(s.identification->bandLowHz);
    bandHigh_->setValue(s.identification->bandHighHz);
    quietBegin_->setValue(s.identification->noiseBeginSeconds);
    quietEnd_->setValue(s.identification->noiseEndSeconds);
  }
  loadingProblem_ = false;
}

bool IdentificationPage::applyProblem(const IdentificationSpec& id, const QString& what) {
  try {
    validateIdentification(id, doc_->session().rig);
    std::vector<ident::Unknown> u;
    for (const UnknownBounds& b : id.unknowns) u.push_back({b.name, b.min, b.max});
    ident::validateUnknowns(u);
    if (u.empty()) throw InputError("identification.unknowns", "search at least one unknown");
  } catch (const std::exception& e) {
    status_->setText(QString::fromStdString(e.what()));
    QTimer::singleShot(0, this, &IdentificationPage::reloadProblem);  // not inside the table's own signal
    return false;
  }
  status_->setText(what);
  doc_->setIdentification(id, what);
  return true;
}

bool IdentificationPage::setUnknown(const std::string& name, bool searched, double min, double max) {
  if (!doc_->session().identification) return false;
  IdentificationSpec id = *doc_->session().identification;
  auto& u = id.unknowns;
  const auto it = std::find_if(u.begin(), u.end(), [&](const UnknownBounds& b) { return b.name == name; });
  if (it != u.end()) lastBounds_[name] = {it->min, it->max};
  if (it != u.end()) u.erase(it);
  if (searched) u.push_back({name, min, max});
  std::sort(u.begin(), u.end(), [](const UnknownBounds& a, const UnknownBounds& b) { return a.name < b.name; });  // as read
  return applyProblem(id, searched ? tr("Search %1 in [%2, %3]").arg(QString::fromStdString(name)).arg(min).arg(max)
                                   : tr("Hold %1 at the rig's value").arg(QString::fromStdString(name)));
}

bool IdentificationPage::setBand(double lowHz, double highHz) {
  if (!doc_->session().identification) return false;
  IdentificationSpec id = *doc_->session().identification;
  if (id.bandLowHz == lowHz && id.bandHighHz == highHz) return true;
  id.bandLowHz = lowHz;
  id.bandHighHz = highHz;
  return applyProblem(id, tr("Identification band %1-%2 Hz").arg(lowHz).arg(highHz));
}

bool IdentificationPage::setNoiseWindow(double begin, double end) {
  if (!doc_->session().identification) return false;
  IdentificationSpec id = *doc_->session().identification;
  if (end <= begin) begin = end = 0.0;  // none
  if (id.noiseBeginSeconds == begin && id.noiseEndSeconds == end) return true;
  id.noiseBeginSeconds = begin;
  id.noiseEndSeconds = end;
  return applyProblem(id, id.hasNoiseWindow() ? tr("Quiet window %1-%2 s").arg(begin).arg(end) : tr("No quiet window"));
}

void IdentificationPage::onProblemCellChanged(int row, int) {
  if (loadingProblem_ || row < 0 || row >= unknowns_->rowCount()) return;
  bool okMin = false, okMax = false;
  const double min = unknowns_->item(row, 1)->text().toDouble(&okMin);
  const double max = unknowns_->item(row, 2)->text().toDouble(&okMax);
  const std::string name = kUnknownNames[row];
  if (!okMin || !okMax) {
    status_->setText(tr("identification.unknowns.%1: min and max must be numbers").arg(QString::fromStdString(name)));
    QTimer::singleShot(0, this, &IdentificationPage::reloadProblem);
    return;
  }
  // Deferred: the edit replaces the table's items, which must not happen in their signal.
  const bool searched = unknowns_->item(row, 0)->checkState() == Qt::Checked;
  QTimer::singleShot(0, this, [this, name, searched, min, max] { setUnknown(name, searched, min, max); });
}

void IdentificationPage::reloadRecords() {
  records_->clear();
  for (const DynamicTestSpec& t : doc_->session().dynamicTests) {
    auto* item = new QListWidgetItem(QString::fromStdString(t.label));
    item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
    item->setCheckState(Qt::Checked);
    item->setToolTip(QString::fromStdString(t.record));
    records_->addItem(item);
  }
  const bool usable = doc_->session().identification && records_->count() > 0;
  run_->setEnabled(usable && !running());
  if (!usable)
    status_->setText(doc_->session().identification ? tr("The session has no shaker records.")
                                                    : tr("The session has no identification block (substructure, unknowns, band)."));
}

IdentificationSettings IdentificationPage::settings() const {
  IdentificationSettings s;
  s.time = time_->isChecked();
  s.frequency = frequency_->isChecked();
  for (int i = 0; i < records_->count(); ++i)
    if (records_->item(i)->checkState() == Qt::Checked) s.records.push_back(records_->item(i)->text().toStdString());
  s.optimizer = ident::optimizerFromName(optimizer_->currentData().toString().toStdString());
  s.pool = pool_->isChecked();
  s.undamaged = undamaged_;
  s.runs = runs_->value();
  s.generations = generations_->value();
  s.seed = static_cast<unsigned long long>(seed_->value());
  s.jobs = jobs_->value();
  return s;
}

void IdentificationPage::setSettings(const IdentificationSettings& s) {
  time_->setChecked(s.time);
  frequency_->setChecked(s.frequency);
  for (int i = 0; i < records_->count(); ++i) {
    const std::string label = records_->item(i)->text().toStdString();
    const bool on = s.records.empty() || std::find(s.records.begin(), s.records.end(), label) != s.records.end();
    records_->item(i)->setCheckState(on ? Qt::Checked : Qt::Unchecked);
  }
  pool_->setChecked(s.pool);
  undamaged_ = s.undamaged;
  showUndamaged();
  updateSummary();
  optimizer_->setCurrentIndex(std::max(0, optimizer_->findData(QString::fromLatin1(ident::optimizerName(s.optimizer)))));
  runs_->setValue(s.runs);
  generations_->setValue(s.generations);
  seed_->setValue(static_cast<int>(s.seed));
  jobs_->setValue(s.jobs);
}

bool IdentificationPage::running() const { return job_->running(); }

bool IdentificationPage::start() {
  if (running()) {
    status_->setText(tr("An identification is running; cancel it first."));
    return false;
  }
  const IdentificationSettings s = settings();
  if (s.records.empty()) {
    status_->setText(tr("Choose at least one record."));
    return false;
  }
  mailbox_ = std::make_shared<IdentificationProgress>();
  history_ = {};
  results_.clear();
  warnings_.clear();
  generationsReceived_ = 0;
  table_->setRowCount(0);
  summary_->clear();
  fitness_->setFigure(nullptr);
  parameters_->setFigure(nullptr);
  overlay_->setFigure(nullptr);
  progress_->setValue(0);
  eta_->clear();
  status_->setText(tr("Starting…"));
  const Session session = doc_->session();
  auto mailbox = mailbox_;
  job_->start(tr("Identification"), [session, s, mailbox](JobContext& c) {
    runIdentification(session, s, *mailbox, [&c] { return c.cancelled(); });
  });
  clock_.start();
  timer_->start();
  run_->setEnabled(false);
  keepUndamaged_->setEnabled(false);
  cancel_->setEnabled(true);
  return true;
}

void IdentificationPage::cancel() {
  if (!running()) return;
  status_->setText(tr("Cancelling…"));
  job_->cancel();
}

void IdentificationPage::pollProgress() {
  IdentificationProgress::Update u = mailbox_->take();
  generationsReceived_ = u.generationsTotal;
  if (u.newRecord) history_ = u.header, history_.samples.clear();
  pendingRedraw_ |= !u.generations.empty() || u.newRecord;
  for (plot::GenerationSample& g : u.generations) history_.samples.push_back(std::move(g));
  // The history plots are redrawn at most 4 times a second (about 4 ms for their four
  // panels), the overlay twice (as the worker posts it); the progress bar, the time left
  // and the window itself keep 10 Hz.
  if (pendingRedraw_ && !history_.samples.empty() && (!sinceDraw_.isValid() || sinceDraw_.elapsed() >= 250 || !running())) {
    sinceDraw_.restart();
    pendingRedraw_ = false;
    fitness_->setFigure(plot::fitnessHistoryFigure(history_));
    parameters_->setFigure(plot::parameterHistoryFigure(history_));
  }
  if (u.overlay) overlay_->setFigure(plot::responseOverlayFigure(*u.overlay));
  for (const IdentifiedRecord& r : u.results) addResultRow(r);
  if (!u.results.empty()) updateSummary();
  for (const QString& w : u.warnings) warnings_ << w;
  progress_->setValue(static_cast<int>(std::lround(1000 * std::clamp(u.fraction, 0.0, 1.0))));
  if (running()) {
    const double elapsed = clock_.elapsed() / 1000.0;
    eta_->setText(u.fraction > 0.01 ? tr("%1 elapsed, about %2 left").arg(duration(elapsed), duration(elapsed * (1 - u.fraction) / u.fraction))
                                    : tr("%1 elapsed").arg(duration(elapsed)));
    if (!u.stage.isEmpty()) status_->setText(u.stage);
  }
}

void IdentificationPage::addResultRow(const IdentifiedRecord& r) {
  results_.push_back(r);
  const ident::RecordIdentification& x = r.result;
  const auto se = x.stdErrors.find("support_kr");
  QStringList bound;
  for (const std::string& b : x.atBound) bound << QString::fromStdString(b);
  const QStringList cells{QString::fromStdString(x.label),
                          r.domain,
                          QString::number(x.parameters.supportKr, 'f', 1),
                          se == x.stdErrors.end() ? QString("-") : QString::number(se->second, 'g', 3),
                          QString::number(x.parameters.alpha, 'g', 4),
                          QString::number(x.parameters.beta, 'g', 4),
                          QString::number(x.fitness, 'g', 5),
                          QString::number(x.evaluations),
                          bound.join(", ")};
  const int row = table_->rowCount();
  table_->insertRow(row);
  for (int c = 0; c < cells.size(); ++c) {
    auto* item = new QTableWidgetItem(cells[c]);
    if (c == 8 && !bound.isEmpty()) {
      item->setForeground(statusColour(StatusTone::Error));
      item->setToolTip(tr("The search ended on its bound: the value is a limit, not an estimate"));
    }
    table_->setItem(row, c, item);
  }
  table_->scrollToBottom();
}

bool IdentificationPage::keepAsUndamaged() {
  if (results_.empty() || running()) return false;
  std::map<std::string, std::vector<ident::SubstructureParameters>> byDomain;
  for (const IdentifiedRecord& r : results_) byDomain[r.domain.toStdString()].push_back(r.result.parameters);
  undamaged_.clear();
  for (const auto& [domain, sets] : byDomain) undamaged_[domain] = ident::meanParameters(sets);
  showUndamaged();
  updateSummary();
  return true;
}

void IdentificationPage::forgetUndamaged() {
  undamaged_.clear();
  showUndamaged();
  updateSummary();
}

void IdentificationPage::showUndamaged() {
  QStringList parts;
  for (const auto& [domain, p] : undamaged_)
    parts << tr("%1 %2 N m/rad").arg(QString::fromStdString(domain)).arg(p.supportKr, 0, 'f', 1);
  undamagedLabel_->setText(parts.isEmpty() ? tr("No undamaged state: no damage detection.")
                                           : tr("Undamaged state (starts the search): %1").arg(parts.join(", ")));
  forgetUndamaged_->setEnabled(!undamaged_.empty());
}

void IdentificationPage::updateSummary() {
  std::map<QString, std::vector<double>> kr;
  double reference = 0.0;
  for (const IdentifiedRecord& r : results_) kr[r.domain].push_back(r.result.parameters.supportKr), reference = r.reference;
  QStringList lines;
  for (const auto& [domain, values] : kr) {
    const ident::ParameterSummary s = ident::summarize(values, reference);
    lines << tr("<b>%1 domain</b>, %2 record(s): mean support_kr %3 N m/rad (std %4) against the static %5 N m/rad; "
                "mean error %6 %, error of the mean %7 %")
                 .arg(domain)
                 .arg(values.size())
                 .arg(s.mean, 0, 'f', 1)
                 .arg(s.std, 0, 'f', 1)
                 .arg(s.reference, 0, 'f', 1)
                 .arg(s.meanErrorPct, 0, 'f', 2)
                 .arg(s.errorOfMeanPct, 0, 'f', 2);
    if (const auto u = undamaged_.find(domain.toStdString()); u != undamaged_.end()) {
      const ident::DamageSummary d = ident::damageIndex(values, u->second.supportKr);
      lines << tr("&nbsp;&nbsp;damage (eq. 3.7) against the undamaged %1 N m/rad: mean %2 %, std %3 %")
                   .arg(u->second.supportKr, 0, 'f', 1)
                   .arg(100 * d.mean, 0, 'f', 2)
                   .arg(100 * d.std, 0, 'f', 2);
    }
  }
  summary_->setText(lines.join("<br>"));
}

void IdentificationPage::endRun(bool completed, const QString& message) {
  pollProgress();  // what the worker posted before it returned
  timer_->stop();
  run_->setEnabled(doc_->session().identification && records_->count() > 0);
  keepUndamaged_->setEnabled(!results_.empty());
  cancel_->setEnabled(false);
  QString text = message;
  if (completed) progress_->setValue(1000);
  if (!warnings_.isEmpty()) text += "\n" + tr("Warnings:") + "\n" + warnings_.join("\n");
  status_->setText(text);
  eta_->setText(tr("%1 records in %2").arg(results_.size()).arg(duration(clock_.elapsed() / 1000.0)));
  emit runEnded(completed);
}

QString IdentificationPage::statusText() const { return status_->text(); }
QString IdentificationPage::summaryText() const { return summary_->text(); }

}  // namespace spud::gui
