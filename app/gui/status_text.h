#pragma once
// Status-line text shared by the pages: an error message (the core's, which may contain
// '<' or '&') as rich text in the palette's error colour.
#include <QString>

#include "app/gui/palette.h"

namespace spud::gui {

inline QString errorHtml(const QString& message) {
  QString html = QStringLiteral("<span style='color:");
  html += statusColour(StatusTone::Error).name();
  html += QStringLiteral("'>");
  html += message.toHtmlEscaped();
  html += QStringLiteral("</span>");
  return html;
}

}  // namespace spud::gui
