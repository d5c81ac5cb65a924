#pragma once
// One static test of the calibration page (spring supports or leg sway): the table as
// the calibration/static reader reads it, in an editable table (editing a cell refits),
// an "Import CSV…" button for another table file, the fit with its residuals as plots and
// the estimates with their standard errors — the numbers `spudlab-cli calibrate
// springs|legs` prints for the same table. The fits take milliseconds, so they run on
// the GUI thread. Edits and imports stay on this page: the session's file is not changed.
#include <QString>
#include <QWidget>
#include <vector>

#include "app/gui/static_fit_display.h"
#include "core/session/session.h"

class QLabel;
class QPushButton;
class QTableWidget;

namespace spud::gui {

class PlotWidget;

class StaticTestPanel : public QWidget {
  Q_OBJECT
 public:
  explicit StaticTestPanel(StaticTest test, QWidget* parent = nullptr);

  // Shows the session's table of this test (static_tests.springs or .legs) with the
  // session's half plate length or gravity, or the placeholder saying it has none.
  void showSession(const Session& s);
  // Loads another table file. On a reader or fit error the status line shows the
  // reader's message (file and line) and the current table stays; returns false.
  bool importFile(const QString& path);

  bool hasTable() const { return !lines_.empty(); }
  QTableWidget* dataTable() const { return data_; }
  QTableWidget* estimatesTable() const { return estimates_; }
  PlotWidget* fitPlot() const { return fitPlot_; }
  PlotWidget* residualPlot() const { return residualPlot_; }
  QPushButton* importButton() const { return import_; }
  QString statusText() const;
  QString placeholderText() const;

 signals:
  void refitted(bool ok);

 private:
  StaticFitDisplay fitTable(const cal::CsvTable& table) const;
  void showTable(const cal::CsvTable& table, const StaticFitDisplay& fit);
  void showFit(const StaticFitDisplay& fit);
  void refitFromEditor();
  cal::CsvTable tableFromEditor() const;
  void showPlaceholder(const QString& text);
  void clearFit();
  void setError(const QString& message);

  StaticTest test_;
  double setting_ = 0.0;  // half plate length (m) or gravity (m/s^2), from the session
  QString tableName_;     // what the reader's messages call the table ("springs.csv")
  std::vector<int> lines_;  // the file line of each row of the editor
  bool filling_ = false;
  QPushButton* import_;
  QLabel* source_;
  QLabel* status_;
  QTableWidget* data_;
  QTableWidget* estimates_;
  QLabel* notes_;
  PlotWidget* fitPlot_;
  PlotWidget* residualPlot_;
};

}  // namespace spud::gui
