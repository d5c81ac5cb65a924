#include "app/gui/impact_tests_editor.h"

#include <QFileDialog>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QTimer>
#include <exception>

#include "acquisition/scope/scope_import.h"
#include "app/gui/record_editor_layout.h"
#include "app/gui/session_document.h"
#include "app/gui/session_paths.h"

namespace spud::gui {
namespace {

std::string fieldOf(std::size_t row, const char* member) {
  std::string f = "impact_tests[";
  f += std::to_string(row);
  f += "].";
  f += member;
  return f;
}

QStringList toQt(const std::vector<std::string>& v) {
  QStringList out;
  for (const std::string& s : v) out << QString::fromStdString(s);
  return out;
}

}  // namespace

ImpactTestsEditor::ImpactTestsEditor(SessionDocument* doc, QWidget* parent) : QWidget(parent), doc_(doc) {
  table_ = new QTableWidget(0, 2);
  table_->setObjectName("hammerRecords");
  table_->setHorizontalHeaderLabels({tr("Hammer record"), tr("Response channels")});
  table_->setToolTip(tr("Paths are relative to the session folder; double-click the channels to change them "
                        "(comma-separated, as the record names them: CH2, CH7)"));
  auto* add = new QPushButton(tr("Add hammer record…"));
  add->setToolTip(tr("A scope CSV of hammer hits inside the session folder"));
  auto* remove = new QPushButton(tr("Remove"));
  status_ = layOutRecordEditor(this, table_, {add, remove});

  connect(add, &QPushButton::clicked, this, [this] {
    const QString csv = QFileDialog::getOpenFileName(this, tr("Hammer record"), doc_->folder(), tr("Scope CSV (*.csv *.CSV)"));
    if (!csv.isEmpty()) addRecord(csv);
  });
  connect(remove, &QPushButton::clicked, this, [this] { removeRecord(table_->currentRow()); });
  connect(table_, &QTableWidget::cellChanged, this, [this](int row, int column) {
    if (loading_ || column != 1) return;
    QStringList channels;
    for (const QString& c : table_->item(row, 1)->text().split(',', Qt::SkipEmptyParts)) channels << c.trimmed();
    // Deferred: the edit reloads the table, which must not happen inside its own signal.
    QTimer::singleShot(0, this, [this, row, channels] { setChannels(row, channels); });
  });
  connect(doc_, &SessionDocument::impactTestsChanged, this, &ImpactTestsEditor::reload);
  connect(doc_, &SessionDocument::sessionReplaced, this, &ImpactTestsEditor::reload);
  reload();
}

QString ImpactTestsEditor::statusText() const { return status_->text(); }

void ImpactTestsEditor::reload() {
  loading_ = true;
  const auto& tests = doc_->session().impactTests;
  table_->setRowCount(static_cast<int>(tests.size()));
  for (int i = 0; i < table_->rowCount(); ++i) {
    const ImpactTestSpec& t = tests[static_cast<size_t>(i)];
    auto* record = new QTableWidgetItem(QString::fromStdString(t.record));
    record->setFlags(record->flags() & ~Qt::ItemIsEditable);
    table_->setItem(i, 0, record);
    table_->setItem(i, 1, new QTableWidgetItem(t.channels.empty() ? QString() : toQt(t.channels).join(", ")));
  }
  table_->resizeColumnsToContents();
  loading_ = false;
}

QStringList ImpactTestsEditor::channelsOf(const std::string& record, const std::string& field) {
  try {
    const acq::ScopeRecord r = acq::importScopeCsv(doc_->session().resolve(record, field));
    QStringList names;
    for (const acq::ScopeChannel& c : r.channels) names << QString::fromStdString(c.name);
    return names;
  } catch (const std::exception& e) {
    status_->setText(QString::fromStdString(field + ": ") + QString::fromStdString(e.what()));
    return {};
  }
}

bool ImpactTestsEditor::apply(const std::vector<ImpactTestSpec>& tests, const QString& what) {
  Session s = doc_->session();
  s.impactTests = tests;
  try {
    validateImpactTests(s);
  } catch (const std::exception& e) {
    status_->setText(QString::fromStdString(e.what()));
    reload();
    return false;
  }
  status_->setText(what);
  doc_->setImpactTests(tests, what);
  return true;
}

bool ImpactTestsEditor::addRecord(const QString& scopeCsv, const QStringList& channels) {
  std::vector<ImpactTestSpec> tests = doc_->session().impactTests;
  const std::size_t row = tests.size();
  QString error;
  ImpactTestSpec t;
  t.record = sessionRelativePath(*doc_, scopeCsv, fieldOf(row, "record"), error);
  if (t.record.empty()) {
    status_->setText(error);
    return false;
  }
  const QStringList held = channelsOf(t.record, fieldOf(row, "record"));
  if (held.isEmpty()) return false;
  QStringList use = channels;
  if (use.isEmpty() && !tests.empty())
    for (const QString& c : toQt(tests.back().channels))
      if (held.contains(c)) use << c;
  if (use.isEmpty()) use = held;
  tests.push_back(t);
  if (!setChannelsIn(tests, row, use, held)) return false;
  return apply(tests, tr("Add hammer record %1").arg(QString::fromStdString(t.record)));
}

bool ImpactTestsEditor::setChannels(int row, const QStringList& channels) {
  std::vector<ImpactTestSpec> tests = doc_->session().impactTests;
  if (row < 0 || row >= static_cast<int>(tests.size())) return false;
  const auto r = static_cast<std::size_t>(row);
  if (toQt(tests[r].channels) == channels) return true;
  const QStringList held = channelsOf(tests[r].record, fieldOf(r, "record"));
  if (held.isEmpty() || !setChannelsIn(tests, r, channels, held)) {
    reload();
    return false;
  }
  return apply(tests, tr("Response channels of %1: %2").arg(QString::fromStdString(tests[r].record), channels.join(", ")));
}

bool ImpactTestsEditor::setChannelsIn(std::vector<ImpactTestSpec>& tests, std::size_t row, const QStringList& channels,
                                      const QStringList& held) {
  for (const QString& c : channels)
    if (!held.contains(c)) {
      status_->setText(QString::fromStdString(fieldOf(row, "channels")) + tr(": no channel '%1' in %2 (it holds %3)")
                                                                              .arg(c, QString::fromStdString(tests[row].record), held.join(", ")));
      return false;
    }
  tests[row].channels.clear();
  for (const QString& c : channels) tests[row].channels.push_back(c.toStdString());
  return true;
}

bool ImpactTestsEditor::removeRecord(int row) {
  std::vector<ImpactTestSpec> tests = doc_->session().impactTests;
  if (row < 0 || row >= static_cast<int>(tests.size())) {
    status_->setText(tr("Select the hammer record to remove."));
    return false;
  }
  const QString record = QString::fromStdString(tests[static_cast<size_t>(row)].record);
  tests.erase(tests.begin() + row);
  return apply(tests, tr("Remove hammer record %1 (its file stays on disk)").arg(record));
}

}  // namespace spud::gui
