#include "app/gui/recent_sessions.h"

#include <QDir>
#include <QFileInfo>
#include <QSettings>

namespace spud::gui {

namespace {
constexpr int kMax = 8;
const char* kKey = "recentSessions";
}  // namespace

QStringList recentSessions() {
  QStringList out;
  for (const QString& f : QSettings().value(kKey).toStringList())
    if (QFileInfo(f).exists() && !out.contains(f)) out << f;
  return out;
}

void addRecentSession(const QString& folder) {
  const QString f = QDir::cleanPath(QFileInfo(folder).absoluteFilePath());
  QStringList l = QSettings().value(kKey).toStringList();
  l.removeAll(f);
  l.prepend(f);
  while (l.size() > kMax) l.removeLast();
  QSettings().setValue(kKey, l);
}

}  // namespace spud::gui
