#pragma once
// The session's shaker records (dynamic_tests): each scope record with its label and the
// drive WAV that made it, as a table on the Import page. Records are added from files
// inside the session folder (named relative to it, as the session format requires) and
// paired with their drive WAVs; every change is one undo step, and a change the session
// would refuse (a label used twice, a file outside the folder or missing) is not applied
// and the message names dynamic_tests[i].field.
#include <QWidget>
#include <string>
#include <vector>

#include "core/session/session.h"

class QLabel;
class QTableWidget;

namespace spud::gui {

class SessionDocument;

class ShakerRecordsEditor : public QWidget {
  Q_OBJECT
 public:
  explicit ShakerRecordsEditor(SessionDocument* doc, QWidget* parent = nullptr);
  QTableWidget* table() const { return table_; }
  QString statusText() const;

  // What the buttons do (file dialogs aside), also for the tests. An empty label becomes
  // F<n>. Each returns whether the change was applied.
  bool addRecord(const QString& scopeCsv, const QString& driveWav, const QString& label = {});
  bool pairExcitation(int row, const QString& driveWav);
  bool setLabel(int row, const QString& label);
  bool removeRecord(int row);

 private:
  void reload();
  bool apply(const std::vector<DynamicTestSpec>& tests, const QString& what);
  // The path relative to the session folder, or "" with the reason on the status line.
  std::string relative(const QString& path, const std::string& field);

  SessionDocument* doc_;
  QTableWidget* table_;
  QLabel* status_;
  bool loading_ = false;
};

}  // namespace spud::gui
