#pragma once
// Offscreen rendering of a figure: into a QImage (PNG) or onto a PDF page (QPdfWriter).
// Needs a QGuiApplication (fonts) but no display: QT_QPA_PLATFORM=offscreen suffices.
#include <QImage>
#include <QSize>
#include <QString>
#include <filesystem>

#include "app/plot/figure.h"

namespace spud::plot {

// Text rendering needs a QGuiApplication. A headless caller (the CLI) that has none gets
// one on the offscreen platform, so no display is needed; an existing one is kept.
void ensureOffscreenGuiApplication();

// The figure drawn on a white image of `size` logical px (figure.preferredSize() when
// empty) at `devicePixelRatio` (2 for a high-DPI copy: twice the pixels, same layout).
QImage renderImage(const Figure& figure, QSize size = {}, double devicePixelRatio = 1.0);

// Writes a PNG; throws spud::Error naming the path when the file cannot be written.
void savePng(const Figure& figure, const std::filesystem::path& path, QSize size = {}, double devicePixelRatio = 1.0);

// Writes a one-page vector PDF whose page has the figure's aspect ratio; `size` is the
// layout size in px (as for PNG, so text and margins match). Throws spud::Error.
void savePdf(const Figure& figure, const std::filesystem::path& path, QSize size = {}, const QString& title = {});

// savePng or savePdf by the file's extension (.png, .pdf); spud::InputError for others.
void saveFigure(const Figure& figure, const std::filesystem::path& path, QSize size = {});

}  // namespace spud::plot
