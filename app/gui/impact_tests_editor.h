#pragma once
// The session's hammer records (impact_tests) as a table on the Import page: each scope
// record and the response channels the impact analysis reads from it. Records are added
// from files inside the session folder (named relative to it); the channels are a
// comma-separated list checked against the record itself. Every change is one undo step;
// a change the session would refuse is not applied and the message names
// impact_tests[i].field.
#include <QStringList>
#include <QWidget>
#include <string>
#include <vector>

#include "core/session/session.h"

class QLabel;
class QTableWidget;

namespace spud::gui {

class SessionDocument;

class ImpactTestsEditor : public QWidget {
  Q_OBJECT
 public:
  explicit ImpactTestsEditor(SessionDocument* doc, QWidget* parent = nullptr);
  QTableWidget* table() const { return table_; }
  QString statusText() const;

  // What the buttons and cells do (file dialogs aside), also for the tests. Empty
  // `channels` on add: those of the previous hammer record that this one holds, else all
  // of its channels. Each returns whether the change was applied.
  bool addRecord(const QString& scopeCsv, const QStringList& channels = {});
  bool setChannels(int row, const QStringList& channels);
  bool removeRecord(int row);

 private:
  void reload();
  bool apply(const std::vector<ImpactTestSpec>& tests, const QString& what);
  // The channel names the record holds, or empty with the reason on the status line.
  QStringList channelsOf(const std::string& record, const std::string& field);
  // Puts `channels` into tests[row] when the record holds each (`held`), else says which not.
  bool setChannelsIn(std::vector<ImpactTestSpec>& tests, std::size_t row, const QStringList& channels, const QStringList& held);

  SessionDocument* doc_;
  QTableWidget* table_;
  QLabel* status_;
  bool loading_ = false;
};

}  // namespace spud::gui
