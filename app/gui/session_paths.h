#pragma once
// A file the technician picked, named as the session format requires: relative to the
// session folder and inside it (both record editors use it).
#include <QString>
#include <string>

namespace spud::gui {

class SessionDocument;

// `path` relative to the document's folder, checked by Session::resolve (no path that
// leaves the folder). Empty, with the reason in `error`, for an unsaved session or a file
// outside its folder; `field` names the manifest entry in that reason.
std::string sessionRelativePath(const SessionDocument& doc, const QString& path, const std::string& field, QString& error);

}  // namespace spud::gui
