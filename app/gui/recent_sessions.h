#pragma once
// The list of recently opened or saved session folders, newest first, kept in QSettings
// (key "recentSessions"), at most 8, folders that no longer exist dropped on read.
#include <QStringList>

namespace spud::gui {

QStringList recentSessions();
void addRecentSession(const QString& folder);

}  // namespace spud::gui
