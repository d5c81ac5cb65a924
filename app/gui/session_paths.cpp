#include "app/gui/session_paths.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <exception>

#include "app/gui/session_document.h"

namespace spud::gui {

std::string sessionRelativePath(const SessionDocument& doc, const QString& path, const std::string& field, QString& error) {
  if (doc.folder().isEmpty()) {
    error = QCoreApplication::translate("SessionPaths", "Save the session first: its records are named relative to its folder.");
    return {};
  }
  const QString rel = QDir(doc.folder()).relativeFilePath(QFileInfo(path).absoluteFilePath());
  try {
    doc.session().resolve(rel.toStdString(), field);  // refuses paths leaving the folder
  } catch (const std::exception& e) {
    error = QString::fromStdString(e.what()) + QCoreApplication::translate("SessionPaths", " (copy the file into the session folder first)");
    return {};
  }
  return rel.toStdString();
}

}  // namespace spud::gui
