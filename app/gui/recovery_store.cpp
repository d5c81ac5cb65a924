#include "app/gui/recovery_store.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QStandardPaths>
#include <QTimer>
#include <algorithm>
#include <csignal>
#include <cerrno>
#include <nlohmann/json.hpp>
#include <sys/types.h>

#include "app/gui/session_document.h"
#include "core/util/atomic_file.h"
#include "core/util/error.h"

namespace spud::gui {
namespace {

constexpr const char* kFormat = "spudlab-recovery-1";

bool processAlive(qint64 pid) {
  if (pid <= 0) return false;
  // Signal 0 checks existence only; EPERM means it exists under another user.
  return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}

nlohmann::json readRecovery(const QString& file) {
  QFile f(file);
  if (!f.open(QIODevice::ReadOnly)) throw InputError(file.toStdString(), "cannot read the recovery file");
  const QByteArray bytes = f.readAll();
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(bytes.begin(), bytes.end());
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file.toStdString(), std::string("the recovery file is not valid JSON: ") + e.what());
  }
  if (!j.is_object() || j.value("format", "") != kFormat || !j.contains("manifest") || !j["manifest"].is_object())
    throw InputError(file.toStdString(), std::string("not a SpudLab recovery file (expected format ") + kFormat + ")");
  return j;
}

}  // namespace

QString RecoveryStore::directory() {
  return QDir(QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation)).filePath("recovery");
}

std::vector<RecoveryEntry> RecoveryStore::orphaned() {
  std::vector<RecoveryEntry> out;
  const QDir dir(directory());
  for (const QFileInfo& fi : dir.entryInfoList({"session-*.json"}, QDir::Files)) {
    try {
      const nlohmann::json j = readRecovery(fi.filePath());
      RecoveryEntry e;
      e.file = fi.filePath();
      e.pid = j.value("pid", qint64{0});
      if (e.pid == QCoreApplication::applicationPid() || processAlive(e.pid)) continue;
      e.sessionFolder = QString::fromStdString(j.value("session_folder", ""));
      e.sessionName = QString::fromStdString(j["manifest"].value("name", ""));
      e.savedAt = QDateTime::fromString(QString::fromStdString(j.value("saved_at", "")), Qt::ISODate);
      out.push_back(e);
    } catch (const Error&) {
      // not ours to judge here: left on disk, not offered
    }
  }
  std::sort(out.begin(), out.end(), [](const RecoveryEntry& a, const RecoveryEntry& b) { return a.savedAt > b.savedAt; });
  return out;
}

RecoveryStore::RecoveryStore(SessionDocument* doc, QObject* parent)
    : QObject(parent), doc_(doc), timer_(new QTimer(this)) {
  file_ = QDir(directory()).filePath(QString("session-%1.json").arg(QCoreApplication::applicationPid()));
  timer_->setInterval(30000);
  connect(timer_, &QTimer::timeout, this, [this] {
    if (!pending_) return;
    try {
      autosaveNow();
    } catch (const std::exception& e) {
      pending_ = true;  // try again at the next tick
      emit autosaveFailed(QString::fromStdString(e.what()));
    }
  });
  timer_->start();
  auto edited = [this] { pending_ = true; };
  connect(doc_->undoStack(), &QUndoStack::indexChanged, this, edited);
  connect(doc_, &SessionDocument::sessionReplaced, this, edited);
  // Saved: nothing left to recover.
  connect(doc_, &SessionDocument::saved, this, [this] { removeOwnFile(); });
}

RecoveryStore::~RecoveryStore() { removeOwnFile(); }

void RecoveryStore::setInterval(int milliseconds) { timer_->setInterval(milliseconds); }

void RecoveryStore::autosaveNow() {
  pending_ = false;
  if (!doc_->hasUnsavedEdits()) {
    removeOwnFile();
    return;
  }
  const nlohmann::json j{{"format", kFormat},
                         {"pid", QCoreApplication::applicationPid()},
                         {"saved_at", QDateTime::currentDateTimeUtc().toString(Qt::ISODate).toStdString()},
                         {"session_folder", doc_->folder().toStdString()},
                         {"manifest", sessionToJson(doc_->session())}};
  QDir().mkpath(directory());
  writeFileAtomically(file_.toStdString(), j.dump(1) + "\n");
  emit autosaved(file_);
}

void RecoveryStore::restore(const RecoveryEntry& e) {
  const nlohmann::json j = readRecovery(e.file);
  doc_->openRecovered(j["manifest"], e.sessionFolder, e.file.toStdString());
  autosaveNow();  // this process keeps the edits safe before the old file goes
  QFile::remove(e.file);
}

void RecoveryStore::discard(const RecoveryEntry& e) { QFile::remove(e.file); }

void RecoveryStore::removeOwnFile() {
  pending_ = false;
  QFile::remove(file_);
}

}  // namespace spud::gui
