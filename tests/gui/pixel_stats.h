#pragma once
// Pixel statistics for the GUI tests: pictures are checked by what they contain (not
// blank, curve-coloured pixels, dark text pixels where the labels go), never against a
// golden image.
#include <QColor>
#include <QImage>
#include <QRect>
#include <cstdlib>

namespace spud::test {

// Pixels in `r` (whole image when empty) that differ from white by more than `tol`
// in any channel.
inline int nonWhitePixels(const QImage& img, QRect r = {}, int tol = 24) {
  if (r.isNull()) r = img.rect();
  r = r.intersected(img.rect());
  int n = 0;
  for (int y = r.top(); y <= r.bottom(); ++y)
    for (int x = r.left(); x <= r.right(); ++x) {
      const QColor c = img.pixelColor(x, y);
      if (255 - c.red() > tol || 255 - c.green() > tol || 255 - c.blue() > tol) ++n;
    }
  return n;
}

// Pixels within `tol` of colour `c` (per channel).
inline int pixelsNear(const QImage& img, const QColor& c, int tol = 40, QRect r = {}) {
  if (r.isNull()) r = img.rect();
  r = r.intersected(img.rect());
  int n = 0;
  for (int y = r.top(); y <= r.bottom(); ++y)
    for (int x = r.left(); x <= r.right(); ++x) {
      const QColor p = img.pixelColor(x, y);
      if (std::abs(p.red() - c.red()) <= tol && std::abs(p.green() - c.green()) <= tol && std::abs(p.blue() - c.blue()) <= tol) ++n;
    }
  return n;
}

// Dark pixels (text, axes) in `r`.
inline int darkPixels(const QImage& img, QRect r, int below = 110) {
  r = r.intersected(img.rect());
  int n = 0;
  for (int y = r.top(); y <= r.bottom(); ++y)
    for (int x = r.left(); x <= r.right(); ++x) {
      const QColor p = img.pixelColor(x, y);
      if (p.red() < below && p.green() < below && p.blue() < below) ++n;
    }
  return n;
}

}  // namespace spud::test
