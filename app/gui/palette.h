#pragma once
// The application's light and dark palettes and the status colours the pages put on text
// (an error, a warning, a good result, a muted row). Status colours are chosen per palette
// so that each reads against the palette's window and base backgrounds with a contrast of
// at least 4.5:1 (WCAG AA for body text); a fixed dark red on a dark theme would not.
// Plots stay black on white in every palette, like the report's figures.
#include <QColor>
#include <QPalette>
#include <QString>

class QApplication;

namespace spud::gui {

enum class StatusTone { Error, Warning, Good, Muted };

// "light" and "dark" (Fusion style, SpudLab's palettes) or "system" (the platform's).
// Returns false for an unknown name.
bool applyPalette(QApplication& app, const QString& name);
QPalette lightPalette();
QPalette darkPalette();

// The colour of `tone` for text on `palette` (the application's when omitted).
QColor statusColour(StatusTone tone, const QPalette& palette);
QColor statusColour(StatusTone tone);

// WCAG 2 contrast ratio of two colours, 1 (equal) to 21 (black on white).
double contrastRatio(const QColor& a, const QColor& b);

}  // namespace spud::gui
