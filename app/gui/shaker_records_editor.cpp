#include "app/gui/shaker_records_editor.h"

#include <QFileDialog>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QTimer>
#include <algorithm>

#include "app/gui/record_editor_layout.h"
#include "app/gui/session_document.h"
#include "app/gui/session_paths.h"
#include "core/util/error.h"

namespace spud::gui {

ShakerRecordsEditor::ShakerRecordsEditor(SessionDocument* doc, QWidget* parent) : QWidget(parent), doc_(doc) {
  table_ = new QTableWidget(0, 3);
  table_->setObjectName("shakerRecords");
  table_->setHorizontalHeaderLabels({tr("Label"), tr("Scope record"), tr("Drive WAV")});
  table_->setToolTip(tr("Paths are relative to the session folder; double-click a label to rename it"));
  auto* add = new QPushButton(tr("Add record…"));
  add->setToolTip(tr("A scope CSV inside the session folder, then the drive WAV that made it"));
  auto* pair = new QPushButton(tr("Pair drive WAV…"));
  auto* remove = new QPushButton(tr("Remove"));
  status_ = layOutRecordEditor(this, table_, {add, pair, remove});

  connect(add, &QPushButton::clicked, this, [this] {
    const QString csv = QFileDialog::getOpenFileName(this, tr("Scope record"), doc_->folder(), tr("Scope CSV (*.csv *.CSV)"));
    if (csv.isEmpty()) return;
    const QString wav = QFileDialog::getOpenFileName(this, tr("Drive WAV of this record (cancel: none)"), doc_->folder(), tr("WAV (*.wav)"));
    addRecord(csv, wav);
  });
  connect(pair, &QPushButton::clicked, this, [this] {
    const QString wav = QFileDialog::getOpenFileName(this, tr("Drive WAV"), doc_->folder(), tr("WAV (*.wav)"));
    if (!wav.isEmpty()) pairExcitation(table_->currentRow(), wav);
  });
  connect(remove, &QPushButton::clicked, this, [this] { removeRecord(table_->currentRow()); });
  connect(table_, &QTableWidget::cellChanged, this, [this](int row, int column) {
    if (loading_ || column != 0) return;
    const QString label = table_->item(row, 0)->text();
    // Deferred: the edit reloads the table, which must not happen inside its own signal.
    QTimer::singleShot(0, this, [this, row, label] { setLabel(row, label); });
  });
  connect(doc_, &SessionDocument::dynamicTestsChanged, this, &ShakerRecordsEditor::reload);
  connect(doc_, &SessionDocument::sessionReplaced, this, &ShakerRecordsEditor::reload);
  reload();
}

QString ShakerRecordsEditor::statusText() const { return status_->text(); }

void ShakerRecordsEditor::reload() {
  loading_ = true;
  const auto& tests = doc_->session().dynamicTests;
  table_->setRowCount(static_cast<int>(tests.size()));
  for (int i = 0; i < table_->rowCount(); ++i) {
    const DynamicTestSpec& t = tests[static_cast<size_t>(i)];
    const QStringList cells{QString::fromStdString(t.label), QString::fromStdString(t.record),
                            t.excitation.empty() ? tr("(none)") : QString::fromStdString(t.excitation)};
    for (int c = 0; c < 3; ++c) {
      auto* item = new QTableWidgetItem(cells[c]);
      if (c > 0) item->setFlags(item->flags() & ~Qt::ItemIsEditable);
      table_->setItem(i, c, item);
    }
  }
  table_->resizeColumnsToContents();
  loading_ = false;
}

std::string ShakerRecordsEditor::relative(const QString& path, const std::string& field) {
  QString error;
  const std::string rel = sessionRelativePath(*doc_, path, field, error);
  if (rel.empty()) status_->setText(error);
  return rel;
}

bool ShakerRecordsEditor::apply(const std::vector<DynamicTestSpec>& tests, const QString& what) {
  Session s = doc_->session();
  s.dynamicTests = tests;
  try {
    validateDynamicTests(s);
  } catch (const std::exception& e) {
    status_->setText(QString::fromStdString(e.what()));
    reload();
    return false;
  }
  status_->setText(what);
  doc_->setDynamicTests(tests, what);
  return true;
}

bool ShakerRecordsEditor::addRecord(const QString& scopeCsv, const QString& driveWav, const QString& label) {
  std::vector<DynamicTestSpec> tests = doc_->session().dynamicTests;
  std::string field = "dynamic_tests[";
  field += std::to_string(tests.size());
  field += "]";
  DynamicTestSpec t;
  t.record = relative(scopeCsv, field + ".record");
  if (t.record.empty()) return false;
  if (!driveWav.isEmpty()) {
    t.excitation = relative(driveWav, field + ".excitation");
    if (t.excitation.empty()) return false;
  }
  t.label = label.toStdString();
  for (int n = static_cast<int>(tests.size()) + 1; t.label.empty(); ++n) {
    const std::string candidate = "F" + std::to_string(n);
    if (std::none_of(tests.begin(), tests.end(), [&](const DynamicTestSpec& o) { return o.label == candidate; })) t.label = candidate;
  }
  tests.push_back(t);
  return apply(tests, tr("Add shaker record %1").arg(QString::fromStdString(t.label)));
}

bool ShakerRecordsEditor::pairExcitation(int row, const QString& driveWav) {
  std::vector<DynamicTestSpec> tests = doc_->session().dynamicTests;
  if (row < 0 || row >= static_cast<int>(tests.size())) {
    status_->setText(tr("Select the record to pair."));
    return false;
  }
  std::string field = "dynamic_tests[";
  field += std::to_string(row);
  field += "].excitation";
  const std::string rel = relative(driveWav, field);
  if (rel.empty()) return false;
  tests[static_cast<size_t>(row)].excitation = rel;
  return apply(tests, tr("Pair %1 with %2").arg(QString::fromStdString(tests[static_cast<size_t>(row)].label), QString::fromStdString(rel)));
}

bool ShakerRecordsEditor::setLabel(int row, const QString& label) {
  std::vector<DynamicTestSpec> tests = doc_->session().dynamicTests;
  if (row < 0 || row >= static_cast<int>(tests.size())) return false;
  if (tests[static_cast<size_t>(row)].label == label.toStdString()) return true;
  const QString old = QString::fromStdString(tests[static_cast<size_t>(row)].label);
  tests[static_cast<size_t>(row)].label = label.trimmed().toStdString();
  return apply(tests, tr("Rename shaker record %1 to %2").arg(old, label.trimmed()));
}

bool ShakerRecordsEditor::removeRecord(int row) {
  std::vector<DynamicTestSpec> tests = doc_->session().dynamicTests;
  if (row < 0 || row >= static_cast<int>(tests.size())) {
    status_->setText(tr("Select the record to remove."));
    return false;
  }
  const QString label = QString::fromStdString(tests[static_cast<size_t>(row)].label);
  tests.erase(tests.begin() + row);
  return apply(tests, tr("Remove shaker record %1 (its files stay on disk)").arg(label));
}

}  // namespace spud::gui
