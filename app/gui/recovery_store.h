#pragma once
// Autosave and crash recovery. While the document holds unsaved edits, its manifest is
// written every `interval` to a recovery file of this process (atomically: a kill leaves
// the previous autosave or the new one); saving, discarding or closing normally removes
// it. A recovery file whose process is gone is what an abnormal exit (crash, kill, power
// cut) left behind: the next start offers it back. Files of processes still running
// (another SpudLab window) are never offered. Nothing in a recovery file is executed: it
// is read back as a session manifest through the same parser as session.json.
#include <QDateTime>
#include <QObject>
#include <QString>
#include <vector>

class QTimer;

namespace spud::gui {

class SessionDocument;

struct RecoveryEntry {
  QString file;           // the recovery file
  QString sessionFolder;  // where the session lives ("" when never saved)
  QString sessionName;
  QDateTime savedAt;
  qint64 pid = 0;         // the process that wrote it
};

class RecoveryStore : public QObject {
  Q_OBJECT
 public:
  explicit RecoveryStore(SessionDocument* doc, QObject* parent = nullptr);
  ~RecoveryStore() override;  // a normal exit: removes this process's file

  // Where recovery files live (the application's local data folder, "recovery").
  static QString directory();
  // Files left by processes that are no longer running, newest first. Unreadable files
  // are left alone (and not listed).
  static std::vector<RecoveryEntry> orphaned();

  void setInterval(int milliseconds);
  QString file() const { return file_; }
  // Writes the recovery file now when there are unsaved edits, removes it otherwise.
  void autosaveNow();
  // Loads `e` into the document (modified, to be saved by the user) and removes its file;
  // this process's own recovery file takes over. Throws InputError for an unreadable file.
  void restore(const RecoveryEntry& e);
  static void discard(const RecoveryEntry& e);

 signals:
  void autosaved(const QString& file);
  void autosaveFailed(const QString& message);  // a timed autosave could not write (disk full...)

 private:
  void removeOwnFile();

  SessionDocument* doc_;
  QTimer* timer_;
  QString file_;
  bool pending_ = false;  // an edit since the last autosave
};

}  // namespace spud::gui
