#pragma once
// Import page: open or drop oscilloscope CSV exports; the import runs in a background
// job; the detected vendor and layout, the importer's warnings (with line numbers), a
// table of the channels (unit, range, clipped and invalid samples, what the session's
// channel map says each one measures) and time plots of all channels with clipping
// highlighted.
#include <QStringList>
#include <QWidget>
#include <memory>

#include "acquisition/scope/scope_record.h"

class QLabel;
class QListWidget;
class QTableWidget;
class QScrollArea;

namespace spud::gui {

class BackgroundJob;
class PlotWidget;
class SessionDocument;
class ImpactTestsEditor;
class ShakerRecordsEditor;

class ImportPage : public QWidget {
  Q_OBJECT
 public:
  ImportPage(SessionDocument* doc, QWidget* parent = nullptr);

  void openFile(const QString& path);   // imports in the background
  BackgroundJob* job() const { return job_; }
  const acq::ScopeRecord* record() const { return record_.get(); }
  QString vendorText() const;
  QTableWidget* channelTable() const { return table_; }
  PlotWidget* plots() const { return plots_; }
  ShakerRecordsEditor* shakerRecords() const { return records_; }
  ImpactTestsEditor* hammerRecords() const { return hammer_; }

 signals:
  void imported(const QString& path);
  void importFailed(const QString& message);

 protected:
  void dragEnterEvent(QDragEnterEvent* e) override;
  void dropEvent(QDropEvent* e) override;

 private:
  void show(const QString& path);
  SessionDocument* doc_;
  BackgroundJob* job_;
  QLabel *vendor_, *status_;
  QListWidget* warnings_;
  QTableWidget* table_;
  PlotWidget* plots_;
  ShakerRecordsEditor* records_;
  ImpactTestsEditor* hammer_;
  std::shared_ptr<acq::ScopeRecord> record_;
  std::shared_ptr<acq::ScopeRecord> pending_;
  QString pendingPath_;
  QStringList queue_;
};

}  // namespace spud::gui
