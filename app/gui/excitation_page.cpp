#include "app/gui/excitation_page.h"

#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QSplitter>
#include <QVBoxLayout>
#include <utility>

#include "acquisition/excitation/excitation_set.h"
#include "app/gui/background_job.h"
#include "app/gui/plot_widget.h"
#include "app/gui/session_document.h"
#include "app/gui/status_text.h"
#include "app/plot/excitation_figure.h"
#include "core/util/error.h"

namespace spud::gui {

namespace {

QDoubleSpinBox* dspin(double lo, double hi, double v, int decimals, const QString& tip, double step = 1.0) {
  auto* s = new QDoubleSpinBox;
  s->setRange(lo, hi);
  s->setDecimals(decimals);
  s->setSingleStep(step);
  s->setValue(v);
  s->setToolTip(tip);
  return s;
}

QSpinBox* ispin(int lo, int hi, int v, const QString& tip) {
  auto* s = new QSpinBox;
  s->setRange(lo, hi);
  s->setValue(v);
  s->setToolTip(tip);
  return s;
}

}  // namespace

ExcitationPage::ExcitationPage(SessionDocument* doc, QWidget* parent) : QWidget(parent), doc_(doc) {
  job_ = new BackgroundJob(this);
  auto* layout = new QHBoxLayout(this);
  auto* left = new QVBoxLayout;
  auto* box = new QGroupBox(tr("Drive signals"));
  auto* form = new QFormLayout(box);
  type_ = new QComboBox;
  type_->addItems({"random", "multisine", "burst", "sweep"});
  type_->setToolTip(tr("Signal type"));
  bandLow_ = dspin(0, 96000, 200, 1, tr("Low band edge, Hz"), 10);
  bandHigh_ = dspin(0, 96000, 500, 1, tr("High band edge, Hz"), 10);
  rate_ = ispin(1000, 192000, 2000, tr("Sample rate, Hz (the oscilloscope's 2 kS/s by default)"));
  samples_ = ispin(16, 20'000'000, 2048, tr("Driven samples (one period for a multisine)"));
  tail_ = ispin(-1, 20'000'000, -1, tr("Zeros after the drive, samples (auto: twice the drive)"));
  tail_->setSpecialValueText(tr("auto"));
  periods_ = ispin(1, 1000, 1, tr("Multisine periods"));
  seed_ = new QLineEdit("1");
  seed_->setToolTip(tr("Seed of file 1; file i uses seed + i - 1"));
  count_ = ispin(1, acq::kMaxCount, 10, tr("Number of files"));
  rms_ = dspin(0.001, 0.89, acq::kDefaultRmsFs, 3, tr("RMS level, fraction of full scale (FS)"), 0.01);
  crest_ = dspin(acq::kMinCrestLimit, acq::kMaxCrestLimit, 3.0, 2, tr("Crest-factor limit, peak / RMS"), 0.1);
  ramp_ = dspin(0.001, 10, 0.05, 3, tr("Cosine fade-in and fade-out, s"), 0.01);
  format_ = new QComboBox;
  format_->addItems({"pcm24", "pcm16", "float"});
  format_->setToolTip(tr("WAV sample format"));
  form->addRow(tr("type"), type_);
  form->addRow(tr("band low (Hz)"), bandLow_);
  form->addRow(tr("band high (Hz)"), bandHigh_);
  form->addRow(tr("sample rate (Hz)"), rate_);
  form->addRow(tr("samples"), samples_);
  form->addRow(tr("tail (samples)"), tail_);
  form->addRow(tr("periods"), periods_);
  form->addRow(tr("seed"), seed_);
  form->addRow(tr("files"), count_);
  form->addRow(tr("RMS (FS)"), rms_);
  form->addRow(tr("crest limit"), crest_);
  form->addRow(tr("ramp (s)"), ramp_);
  form->addRow(tr("format"), format_);
  left->addWidget(box);
  auto* buttons = new QHBoxLayout;
  generateB_ = new QPushButton(tr("Generate"));
  generateB_->setToolTip(tr("Generate the set in memory and preview it"));
  writeB_ = new QPushButton(tr("Write to folder…"));
  writeB_->setToolTip(tr("Write the WAV files and their sidecars for the signal generator"));
  cancelB_ = new QPushButton(tr("Cancel"));
  cancelB_->setEnabled(false);
  buttons->addWidget(generateB_);
  buttons->addWidget(writeB_);
  buttons->addWidget(cancelB_);
  left->addLayout(buttons);
  progress_ = new QProgressBar;
  progress_->setRange(0, 1000);
  progress_->setValue(0);
  left->addWidget(progress_);
  status_ = new QLabel;
  status_->setObjectName("excitationStatus");
  status_->setWordWrap(true);
  left->addWidget(status_);
  files_ = new QListWidget;
  files_->setObjectName("excitationFiles");
  left->addWidget(files_, 1);
  layout->addLayout(left, 2);
  preview_ = new PlotWidget;
  preview_->setObjectName("excitationPreview");
  preview_->setPlaceholder(tr("Generate the set to preview its drive signals."));
  layout->addWidget(preview_, 5);

  connect(generateB_, &QPushButton::clicked, this, &ExcitationPage::generate);
  connect(writeB_, &QPushButton::clicked, this, &ExcitationPage::chooseFolderAndWrite);
  connect(cancelB_, &QPushButton::clicked, job_, &BackgroundJob::cancel);
  connect(files_, &QListWidget::currentRowChanged, this, &ExcitationPage::showPreview);
  connect(job_, &BackgroundJob::progress, this, [this](double f, const QString& t) {
    progress_->setValue(static_cast<int>(f * 1000));
    status_->setText(t);
  });
  // One handler per job: the action that started it sets onFinished_.
  connect(job_, &BackgroundJob::finished, this, [this] {
    setBusy(false);
    if (auto f = std::exchange(onFinished_, {})) f();
  });
  connect(job_, &BackgroundJob::failed, this, [this](const QString& m) {
    onFinished_ = {};
    setBusy(false);
    status_->setText(errorHtml(m));
  });
}

QString ExcitationPage::statusText() const { return status_->text(); }

void ExcitationPage::setBusy(bool busy) {
  generateB_->setEnabled(!busy);
  writeB_->setEnabled(!busy);
  cancelB_->setEnabled(busy);
}

acq::ExcitationOptions ExcitationPage::options() const {
  acq::ExcitationOptions o;
  o.type = acq::parseSignalType(type_->currentText().toStdString());
  o.band = acq::Band{bandLow_->value(), bandHigh_->value()};
  o.sampleRateHz = rate_->value();
  o.samples = samples_->value();
  if (tail_->value() >= 0) o.tailSamples = tail_->value();
  o.periods = periods_->value();
  bool ok = false;
  const qulonglong seed = seed_->text().trimmed().toULongLong(&ok);
  if (!ok) throw InputError("seed", "'" + seed_->text().toStdString() + "' is not a whole number >= 0");
  o.seed = seed;
  o.count = count_->value();
  o.rmsFs = rms_->value();
  o.crestLimit = crest_->value();
  o.rampSeconds = ramp_->value();
  o.format = acq::parseSampleFormat(format_->currentText().toStdString());
  acq::validate(o);
  return o;
}

std::optional<acq::ExcitationOptions> ExcitationPage::optionsOrShowWhy() {
  try {
    return options();
  } catch (const std::exception& e) {
    status_->setText(errorHtml(QString::fromStdString(e.what())));
    return std::nullopt;
  }
}

void ExcitationPage::generate() {
  if (job_->running()) return;
  const std::optional<acq::ExcitationOptions> valid = optionsOrShowWhy();
  if (!valid) return;
  const acq::ExcitationOptions o = *valid;
  auto result = std::make_shared<std::vector<acq::Excitation>>();
  onFinished_ = [this, result, o] {
    generated_ = std::move(*result);
    generatedOptions_ = o;
    files_->clear();
    for (int i = 0; i < static_cast<int>(generated_.size()); ++i) {
      const acq::Excitation& ex = generated_[i];
      files_->addItem(QString("%1  seed %2  RMS %3 FS  peak %4 FS  crest %5")
                          .arg(QString::fromStdString(acq::excitationFileName("force", i, o.count)))
                          .arg(ex.seed)
                          .arg(ex.stats.rms, 0, 'f', 3)
                          .arg(ex.stats.peak, 0, 'f', 3)
                          .arg(ex.stats.crestFactor, 0, 'f', 2));
    }
    status_->setText(tr("Generated %1 file(s) in memory. Write them to a folder for the signal generator.").arg(generated_.size()));
    if (!generated_.empty()) files_->setCurrentRow(0);
    emit generationFinished();
  };
  setBusy(true);
  progress_->setValue(0);
  job_->start(tr("Generating excitation"), [o, result](JobContext& ctx) {
    for (int i = 0; i < o.count && !ctx.cancelled(); ++i) {
      result->push_back(acq::generateExcitation(o, o.seed + static_cast<std::uint64_t>(i)));
      ctx.report((i + 1.0) / o.count, QString("generated file %1 of %2").arg(i + 1).arg(o.count));
    }
  });
}

void ExcitationPage::showPreview(int index) {
  if (index < 0 || index >= static_cast<int>(generated_.size())) return;
  const acq::Excitation& ex = generated_[index];
  plot::ExcitationPreview e;
  e.title = QString("file %1 (seed %2): %3, %4 Hz, RMS %5 FS, crest %6")
                .arg(index + 1)
                .arg(ex.seed)
                .arg(QString::fromStdString(acq::signalTypeName(generatedOptions_.type)))
                .arg(generatedOptions_.sampleRateHz)
                .arg(ex.stats.rms, 0, 'f', 3)
                .arg(ex.stats.crestFactor, 0, 'f', 2);
  e.samples = ex.samples;
  e.rateHz = generatedOptions_.sampleRateHz;
  e.psd = plot::previewPsd(ex.samples, e.rateHz);
  e.bandHz = std::make_pair(ex.band.lowHz, ex.band.highHz);
  preview_->setFigure(plot::makeExcitationFigure(e));
}

void ExcitationPage::chooseFolderAndWrite() {
  QString start = doc_->folder().isEmpty() ? QDir::homePath() : QDir(doc_->folder()).filePath("excitation");
  const QString folder = QFileDialog::getExistingDirectory(this, tr("Folder for the drive files"), start);
  if (!folder.isEmpty()) writeTo(folder, false);
}

void ExcitationPage::writeTo(const QString& folder, bool overwrite) {
  if (job_->running()) return;
  const std::optional<acq::ExcitationOptions> valid = optionsOrShowWhy();
  if (!valid) return;
  const acq::ExcitationOptions o = *valid;
  auto written = std::make_shared<std::vector<acq::ExcitationFile>>();
  onFinished_ = [this, written, folder] {
    status_->setText(tr("Wrote %1 WAV file(s) with sidecars to %2").arg(written->size()).arg(folder));
    emit writeFinished(folder);
  };
  setBusy(true);
  job_->start(tr("Writing excitation"), [o, folder, overwrite, written](JobContext& ctx) {
    ctx.report(0.0, "generating and writing the set");
    *written = acq::writeExcitationSet(o, folder.toStdString(), "force", overwrite);
    ctx.report(1.0, "written");
  });
}

}  // namespace spud::gui
