#include "app/gui/palette.h"

#include <QApplication>
#include <QStyle>
#include <QStyleFactory>
#include <algorithm>
#include <cmath>
#include <memory>

namespace spud::gui {
namespace {

double linear(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }

double luminance(const QColor& c) {
  return 0.2126 * linear(c.redF()) + 0.7152 * linear(c.greenF()) + 0.0722 * linear(c.blueF());
}

bool isDark(const QPalette& p) { return p.color(QPalette::Window).lightness() < 128; }

}  // namespace

QPalette lightPalette() {
  const std::unique_ptr<QStyle> fusion(QStyleFactory::create("Fusion"));
  return fusion->standardPalette();
}

QPalette darkPalette() {
  QPalette p;
  const QColor window(45, 45, 48), base(30, 30, 32), text(230, 230, 230), disabled(130, 130, 130);
  p.setColor(QPalette::Window, window);
  p.setColor(QPalette::WindowText, text);
  p.setColor(QPalette::Base, base);
  p.setColor(QPalette::AlternateBase, QColor(40, 40, 43));
  p.setColor(QPalette::ToolTipBase, QColor(60, 60, 64));
  p.setColor(QPalette::ToolTipText, text);
  p.setColor(QPalette::PlaceholderText, disabled);
  p.setColor(QPalette::Text, text);
  p.setColor(QPalette::Button, QColor(58, 58, 62));
  p.setColor(QPalette::ButtonText, text);
  p.setColor(QPalette::BrightText, QColor(255, 110, 110));
  p.setColor(QPalette::Light, QColor(80, 80, 85));
  p.setColor(QPalette::Midlight, QColor(68, 68, 72));
  p.setColor(QPalette::Mid, QColor(50, 50, 54));
  p.setColor(QPalette::Dark, QColor(25, 25, 27));
  p.setColor(QPalette::Shadow, QColor(0, 0, 0));
  p.setColor(QPalette::Highlight, QColor(61, 122, 204));
  p.setColor(QPalette::HighlightedText, Qt::white);
  p.setColor(QPalette::Link, QColor(110, 170, 255));
  p.setColor(QPalette::LinkVisited, QColor(190, 140, 255));
  for (const auto role : {QPalette::WindowText, QPalette::Text, QPalette::ButtonText})
    p.setColor(QPalette::Disabled, role, disabled);
  return p;
}

bool applyPalette(QApplication& app, const QString& name) {
  if (name == "system") return true;
  if (name != "light" && name != "dark") return false;
  QApplication::setStyle(QStyleFactory::create("Fusion"));
  app.setPalette(name == "dark" ? darkPalette() : lightPalette());
  return true;
}

QColor statusColour(StatusTone tone, const QPalette& palette) {
  const bool dark = isDark(palette);
  switch (tone) {
    case StatusTone::Error: return dark ? QColor(255, 120, 110) : QColor(190, 0, 0);
    case StatusTone::Warning: return dark ? QColor(240, 180, 70) : QColor(150, 90, 0);
    case StatusTone::Good: return dark ? QColor(100, 210, 130) : QColor(0, 115, 55);
    case StatusTone::Muted: return dark ? QColor(165, 165, 165) : QColor(105, 105, 105);
  }
  return palette.color(QPalette::Text);
}

QColor statusColour(StatusTone tone) { return statusColour(tone, QApplication::palette()); }

double contrastRatio(const QColor& a, const QColor& b) {
  const double la = luminance(a), lb = luminance(b);
  return (std::max(la, lb) + 0.05) / (std::min(la, lb) + 0.05);
}

}  // namespace spud::gui
