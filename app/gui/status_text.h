#pragma once
// Status-line text shared by the pages: an error message (the core's, which may contain
// '<' or '&') as red rich text.
#include <QString>

namespace spud::gui {

inline QString errorHtml(const QString& message) {
  QString html = QStringLiteral("<span style='color:#d50000'>");
  html += message.toHtmlEscaped();
  html += QStringLiteral("</span>");
  return html;
}

}  // namespace spud::gui
