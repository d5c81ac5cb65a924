#include "app/gui/static_test_panel.h"

#include <QFileDialog>
#include <QFileInfo>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>
#include <exception>

#include "app/gui/plot_widget.h"
#include "app/gui/status_text.h"

namespace spud::gui {

namespace {

QTableWidget* makeTable(const QString& objectName) {
  auto* t = new QTableWidget(0, 0);
  t->setObjectName(objectName);
  t->horizontalHeader()->setStretchLastSection(true);
  return t;
}

}  // namespace

StaticTestPanel::StaticTestPanel(StaticTest test, QWidget* parent) : QWidget(parent), test_(test) {
  const bool springs = test_ == StaticTest::Springs;
  import_ = new QPushButton(tr("Import CSV…"));
  import_->setToolTip(springs ? tr("Load another spring-support table (support,force_kN,d1_mm,d2_mm) onto this page")
                              : tr("Load another leg-sway table (test,mass_kg,d1_mm,d2_mm) onto this page"));
  source_ = new QLabel;
  source_->setWordWrap(true);
  status_ = new QLabel;
  status_->setObjectName(springs ? "springsStatus" : "legsStatus");
  status_->setWordWrap(true);
  data_ = makeTable(springs ? "springsTable" : "legsTable");
  data_->setToolTip(tr("The table as the reader reads it (row headers: file lines). Editing a cell refits; the session's "
                       "file is not changed."));
  estimates_ = makeTable(springs ? "springsEstimates" : "legsEstimates");
  estimates_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  estimates_->verticalHeader()->hide();
  notes_ = new QLabel;
  notes_->setWordWrap(true);
  notes_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  fitPlot_ = new PlotWidget;
  fitPlot_->setObjectName(springs ? "springsFitPlot" : "legsFitPlot");
  residualPlot_ = new PlotWidget;
  residualPlot_->setObjectName(springs ? "springsResidualPlot" : "legsResidualPlot");

  auto* top = new QHBoxLayout;
  top->addWidget(import_);
  top->addWidget(source_, 1);
  auto* left = new QWidget;
  auto* leftL = new QVBoxLayout(left);
  leftL->setContentsMargins(0, 0, 0, 0);
  auto* dataBox = new QGroupBox(springs ? tr("Load steps (force kN, dial gauges mm, as in the file)")
                                        : tr("Dead-weight steps (mass kg, dial gauges mm, as in the file)"));
  (new QVBoxLayout(dataBox))->addWidget(data_);
  leftL->addWidget(dataBox, 3);
  auto* estBox = new QGroupBox(tr("Estimates (SI units)"));
  auto* estL = new QVBoxLayout(estBox);
  estL->addWidget(estimates_);
  estL->addWidget(notes_);
  leftL->addWidget(estBox, 2);
  auto* plots = new QSplitter(Qt::Vertical);
  plots->addWidget(fitPlot_);
  plots->addWidget(residualPlot_);
  plots->setStretchFactor(0, 3);
  plots->setStretchFactor(1, 2);
  auto* split = new QSplitter(Qt::Horizontal);
  split->addWidget(left);
  split->addWidget(plots);
  split->setSizes({520, 600});  // the tables need about half the width (relative weights)
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(top);
  layout->addWidget(status_);
  layout->addWidget(split, 1);

  connect(import_, &QPushButton::clicked, this, [this] {
    const QString file = QFileDialog::getOpenFileName(this, tr("Static test table"), QString(), tr("CSV files (*.csv *.CSV *.txt);;All files (*)"));
    if (!file.isEmpty()) importFile(file);
  });
  connect(data_, &QTableWidget::itemChanged, this, [this] {
    if (!filling_) refitFromEditor();
  });
  showPlaceholder(placeholderText());
}

QString StaticTestPanel::statusText() const { return status_->text(); }

QString StaticTestPanel::placeholderText() const {
  return test_ == StaticTest::Springs
             ? tr("This session has no spring-support table (static_tests.springs in session.json), so there is no "
                  "support stiffness to fit. Import one with “Import CSV…”.")
             : tr("This session has no leg-sway table (static_tests.legs in session.json), so there is no sway "
                  "stiffness to fit. Import one with “Import CSV…”.");
}

StaticFitDisplay StaticTestPanel::fitTable(const cal::CsvTable& table) const {
  return test_ == StaticTest::Springs ? springFitDisplay(table, setting_) : legFitDisplay(table, setting_);
}

void StaticTestPanel::showSession(const Session& s) {
  const bool springs = test_ == StaticTest::Springs;
  setting_ = springs ? s.staticTests.halfPlateLength : s.staticTests.gravity;
  const std::optional<std::string>& file = springs ? s.staticTests.springsFile : s.staticTests.legsFile;
  if (!file) {
    showPlaceholder(placeholderText());
    return;
  }
  try {
    const auto path = s.resolve(*file, springs ? "static_tests.springs.file" : "static_tests.legs.file");
    const cal::CsvTable table = cal::CsvTable::read(path);
    clearFit();  // nothing of the previous session's table stays
    source_->setText(tr("Session table: %1").arg(QString::fromStdString(path.string())));
    // A table the reader reads but cannot fit is still shown, so that the bad cell can be
    // corrected here; the reader's message names it.
    tableName_ = QString::fromStdString(table.name());
    filling_ = true;
    showTable(table, {});
    filling_ = false;
    refitFromEditor();
  } catch (const std::exception& e) {
    showPlaceholder(QString::fromStdString(e.what()));
    setError(QString::fromStdString(e.what()));
  }
}

bool StaticTestPanel::importFile(const QString& path) {
  try {
    const cal::CsvTable table = cal::CsvTable::read(path.toStdString());
    const StaticFitDisplay fit = fitTable(table);  // refuses what the reader refuses
    tableName_ = QString::fromStdString(table.name());
    filling_ = true;
    showTable(table, fit);
    filling_ = false;
    source_->setText(tr("Imported (not in the session): %1").arg(path));
    status_->setText(tr("Fitted %1 rows of %2.").arg(data_->rowCount()).arg(tableName_));
    emit refitted(true);
    return true;
  } catch (const std::exception& e) {
    QString message = tr("Not imported, the table shown is unchanged: ");
    message += QString::fromStdString(e.what());
    setError(message);
    emit refitted(false);
    return false;
  }
}

void StaticTestPanel::showTable(const cal::CsvTable& table, const StaticFitDisplay& fit) {
  const int columns = static_cast<int>(table.header().size());
  data_->clear();
  data_->setColumnCount(columns);
  data_->setRowCount(static_cast<int>(table.rows().size()));
  QStringList header, lineLabels;
  for (const std::string& h : table.header()) header << QString::fromStdString(h);
  data_->setHorizontalHeaderLabels(header);
  lines_.clear();
  for (int r = 0; r < data_->rowCount(); ++r) {
    const cal::CsvRow& row = table.rows()[static_cast<std::size_t>(r)];
    lines_.push_back(row.line);
    lineLabels << QString::number(row.line);
    for (int c = 0; c < columns; ++c)
      data_->setItem(r, c, new QTableWidgetItem(c < static_cast<int>(row.cells.size()) ? QString::fromStdString(row.cells[static_cast<std::size_t>(c)]) : QString()));
  }
  data_->setVerticalHeaderLabels(lineLabels);
  data_->resizeColumnsToContents();
  if (fit.fit) showFit(fit);
}

void StaticTestPanel::showFit(const StaticFitDisplay& fit) {
  estimates_->clear();
  estimates_->setColumnCount(static_cast<int>(fit.columns.size()));
  estimates_->setHorizontalHeaderLabels(fit.columns);
  estimates_->setRowCount(static_cast<int>(fit.rows.size()));
  for (int r = 0; r < estimates_->rowCount(); ++r) {
    const auto& row = fit.rows[static_cast<std::size_t>(r)];
    for (int c = 0; c < static_cast<int>(row.size()); ++c) {
      auto* item = new QTableWidgetItem(row[static_cast<std::size_t>(c)].text);
      item->setData(Qt::UserRole, row[static_cast<std::size_t>(c)].value);
      item->setToolTip(row[static_cast<std::size_t>(c)].text);
      estimates_->setItem(r, c, item);
    }
  }
  estimates_->resizeColumnsToContents();
  notes_->setText(fit.notes.join(QLatin1Char('\n')));
  fitPlot_->setFigure(fit.fit);
  residualPlot_->setFigure(fit.residuals);
}

cal::CsvTable StaticTestPanel::tableFromEditor() const {
  // The text the reader would read, every row on its own file line again (blank lines in
  // between), so that its messages point at the lines of the file.
  std::string text;
  int line = 1;
  auto newLine = [&] {
    text += '\n';
    ++line;
  };
  const int headerLine = lines_.empty() ? 1 : std::max(1, lines_.front() - 1);
  while (line < headerLine) newLine();
  for (int c = 0; c < data_->columnCount(); ++c) {
    if (c) text += ',';
    text += data_->horizontalHeaderItem(c)->text().toStdString();
  }
  for (int r = 0; r < data_->rowCount(); ++r) {
    newLine();
    while (line < lines_[static_cast<std::size_t>(r)]) newLine();
    for (int c = 0; c < data_->columnCount(); ++c) {
      if (c) text += ',';
      if (const QTableWidgetItem* item = data_->item(r, c)) text += item->text().toStdString();
    }
  }
  text += '\n';
  return cal::CsvTable::parse(text, tableName_.toStdString());
}

void StaticTestPanel::refitFromEditor() {
  try {
    showFit(fitTable(tableFromEditor()));
    status_->setText(tr("Fitted %1 rows of %2.").arg(data_->rowCount()).arg(tableName_));
    emit refitted(true);
  } catch (const std::exception& e) {
    if (!fitPlot_->figure()) {  // no fit yet (a session table the reader refuses)
      fitPlot_->setPlaceholder(QString::fromStdString(e.what()));
      setError(QString::fromStdString(e.what()));
    } else {
      QString message = tr("Not refitted (the plots show the last fit): ");
      message += QString::fromStdString(e.what());
      setError(message);
    }
    emit refitted(false);
  }
}

void StaticTestPanel::showPlaceholder(const QString& text) {
  filling_ = true;
  data_->clear();
  data_->setRowCount(0);
  data_->setColumnCount(0);
  filling_ = false;
  lines_.clear();
  clearFit();
  source_->clear();
  status_->setText(text);
  fitPlot_->setPlaceholder(text);
}

void StaticTestPanel::clearFit() {
  estimates_->clear();
  estimates_->setRowCount(0);
  estimates_->setColumnCount(0);
  notes_->clear();
  fitPlot_->setFigure(nullptr);
  fitPlot_->setPlaceholder(QString());
  residualPlot_->setFigure(nullptr);
  residualPlot_->setPlaceholder(QString());
}

void StaticTestPanel::setError(const QString& message) { status_->setText(errorHtml(message)); }

}  // namespace spud::gui
