#include "app/gui/import_page.h"

#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QListWidget>
#include <QMimeData>
#include <QPushButton>
#include <QScrollArea>
#include <QSplitter>
#include <QTableWidget>
#include <QTabWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "acquisition/scope/scope_import.h"
#include "app/gui/background_job.h"
#include "app/gui/impact_tests_editor.h"
#include "app/gui/palette.h"
#include "app/gui/plot_widget.h"
#include "app/gui/session_document.h"
#include "app/gui/shaker_records_editor.h"
#include "app/gui/status_text.h"
#include "app/plot/scope_figure.h"

namespace spud::gui {

ImportPage::ImportPage(SessionDocument* doc, QWidget* parent) : QWidget(parent), doc_(doc) {
  setAcceptDrops(true);
  job_ = new BackgroundJob(this);
  auto* layout = new QVBoxLayout(this);
  auto* top = new QHBoxLayout;
  auto* openB = new QPushButton(tr("Open scope CSV…"));
  openB->setToolTip(tr("Or drop CSV files onto this page"));
  top->addWidget(openB);
  vendor_ = new QLabel(tr("Drop oscilloscope CSV exports here (Tektronix, Rigol, Keysight, Siglent, PicoScope, LeCroy, "
                          "OWON, GW Instek, R&S, plain CSV)."));
  vendor_->setObjectName("vendorLabel");
  vendor_->setWordWrap(true);
  top->addWidget(vendor_, 1);
  layout->addLayout(top);
  status_ = new QLabel;
  status_->setObjectName("importStatus");
  layout->addWidget(status_);
  auto* split = new QSplitter(Qt::Vertical);
  auto* info = new QWidget;
  auto* infoL = new QHBoxLayout(info);
  infoL->setContentsMargins(0, 0, 0, 0);
  table_ = new QTableWidget(0, 9);
  table_->setObjectName("scopeChannels");
  table_->setHorizontalHeaderLabels({tr("Channel"), tr("Column"), tr("Unit"), tr("Samples"), tr("Min"), tr("Max"),
                                     tr("Clipped"), tr("Invalid"), tr("Session: quantity / sensitivity")});
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  auto* tBox = new QGroupBox(tr("Channels"));
  (new QVBoxLayout(tBox))->addWidget(table_);
  infoL->addWidget(tBox, 3);
  warnings_ = new QListWidget;
  warnings_->setObjectName("importWarnings");
  auto* wBox = new QGroupBox(tr("Warnings"));
  (new QVBoxLayout(wBox))->addWidget(warnings_);
  infoL->addWidget(wBox, 2);
  split->addWidget(info);
  plots_ = new PlotWidget;
  plots_->setObjectName("scopePlots");
  plots_->setPlaceholder(tr("No record imported yet."));
  auto* scroll = new QScrollArea;
  scroll->setWidget(plots_);
  scroll->setWidgetResizable(true);
  split->addWidget(scroll);
  split->setStretchFactor(0, 1);
  split->setStretchFactor(1, 3);
  layout->addWidget(split, 1);
  records_ = new ShakerRecordsEditor(doc_);
  hammer_ = new ImpactTestsEditor(doc_);
  auto* sessionRecords = new QTabWidget;
  sessionRecords->setObjectName("sessionRecords");
  sessionRecords->addTab(records_, tr("Shaker records (scope record and the drive WAV that made it)"));
  sessionRecords->addTab(hammer_, tr("Hammer records (impact tests and their response channels)"));
  sessionRecords->setMaximumHeight(240);
  layout->addWidget(sessionRecords);

  connect(openB, &QPushButton::clicked, this, [this] {
    const QStringList files = QFileDialog::getOpenFileNames(this, tr("Oscilloscope CSV exports"), doc_->folder(),
                                                            tr("CSV files (*.csv *.CSV *.txt);;All files (*)"));
    for (const QString& f : files) openFile(f);
  });
  connect(job_, &BackgroundJob::progress, this, [this](double, const QString& t) { status_->setText(t); });
  connect(job_, &BackgroundJob::finished, this, [this] {
    record_ = std::move(pending_);
    show(pendingPath_);
    emit imported(pendingPath_);
    if (!queue_.isEmpty()) openFile(queue_.takeFirst());
  });
  connect(job_, &BackgroundJob::failed, this, [this](const QString& m) {
    status_->setText(errorHtml(m));
    emit importFailed(m);
    if (!queue_.isEmpty()) openFile(queue_.takeFirst());
  });
}

QString ImportPage::vendorText() const { return vendor_->text(); }

void ImportPage::openFile(const QString& path) {
  if (job_->running()) {
    queue_ << path;
    return;
  }
  pending_ = std::make_shared<acq::ScopeRecord>();
  pendingPath_ = path;
  auto target = pending_;
  status_->setText(tr("Importing %1…").arg(QFileInfo(path).fileName()));
  job_->start(tr("Importing scope CSV"), [path, target](JobContext& ctx) {
    ctx.report(0.0, "reading " + path);
    *target = acq::importScopeCsv(path.toStdString());
    ctx.report(1.0, "imported");
  });
}

void ImportPage::show(const QString& path) {
  const acq::ScopeRecord& r = *record_;
  vendor_->setText(tr("<b>%1</b>: detected <b>%2</b>%3, %4 channel(s), %5 samples, %6")
                       .arg(QFileInfo(path).fileName().toHtmlEscaped(), QString::fromStdString(acq::formatName(r.format)),
                            r.model.empty() ? QString() : " " + QString::fromStdString(r.model).toHtmlEscaped())
                       .arg(r.channels.size())
                       .arg(r.samples())
                       .arg(std::isfinite(r.sampleInterval) ? tr("dt = %1 s%2").arg(r.sampleInterval, 0, 'g', 4).arg(r.uniformTime ? QString() : tr(" (non-uniform time)"))
                                                            : tr("no time base")));
  status_->setText(tr("Imported %1").arg(path));
  warnings_->clear();
  for (const acq::ImportWarning& w : r.warnings)
    warnings_->addItem(w.line ? tr("line %1: %2").arg(w.line).arg(QString::fromStdString(w.message))
                              : QString::fromStdString(w.message));
  table_->setRowCount(static_cast<int>(r.channels.size()));
  const auto& map = doc_->session().channels;
  for (int i = 0; i < static_cast<int>(r.channels.size()); ++i) {
    const acq::ScopeChannel& c = r.channels[i];
    double lo = INFINITY, hi = -INFINITY;
    for (double v : c.values)
      if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
    QString mapped = tr("not in the channel map");
    for (const ChannelSpec& s : map)
      if (s.channel == c.name)
        mapped = QString("%1 / %2 %3").arg(QString::fromStdString(s.quantity)).arg(s.sensitivity).arg(QString::fromStdString(s.unit));
    const QStringList cells{QString::fromStdString(c.name), QString::fromStdString(c.label), QString::fromStdString(c.unit),
                            QString::number(c.values.size()), QString::number(lo, 'g', 4), QString::number(hi, 'g', 4),
                            QString::number(c.clippedSamples), QString::number(c.invalidSamples), mapped};
    for (int k = 0; k < cells.size(); ++k) {
      auto* it = new QTableWidgetItem(cells[k]);
      if ((k == 6 && c.clippedSamples) || (k == 7 && c.invalidSamples)) it->setForeground(statusColour(StatusTone::Error));
      table_->setItem(i, k, it);
    }
  }
  table_->resizeColumnsToContents();
  plot::ScopeFigureOptions o;
  o.channelMap = map;
  auto fig = plot::makeScopeFigure(r, o);
  plots_->setMinimumHeight(std::max(240, static_cast<int>(r.channels.size()) * 220));
  plots_->setFigure(fig);
}

void ImportPage::dragEnterEvent(QDragEnterEvent* e) {
  if (e->mimeData()->hasUrls()) e->acceptProposedAction();
}

void ImportPage::dropEvent(QDropEvent* e) {
  for (const QUrl& u : e->mimeData()->urls())
    if (u.isLocalFile()) openFile(u.toLocalFile());
  e->acceptProposedAction();
}

}  // namespace spud::gui
