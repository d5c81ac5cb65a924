#include "app/plot/render.h"

#include <QFile>
#include <QPageSize>
#include <QPdfWriter>
#include <algorithm>
#include <cctype>

#include "core/util/error.h"

namespace spud::plot {

namespace {

QSize effective(const Figure& f, QSize s) { return s.isValid() && !s.isEmpty() ? s : f.preferredSize(); }

QString qpath(const std::filesystem::path& p) { return QString::fromStdString(p.string()); }

}  // namespace

QImage renderImage(const Figure& figure, QSize size, double dpr) {
  size = effective(figure, size);
  QImage img(QSize(static_cast<int>(size.width() * dpr), static_cast<int>(size.height() * dpr)), QImage::Format_ARGB32);
  img.setDevicePixelRatio(dpr);
  img.fill(Qt::white);
  QPainter p(&img);
  p.setRenderHint(QPainter::Antialiasing, true);
  p.setRenderHint(QPainter::TextAntialiasing, true);
  figure.draw(p, QRectF(0, 0, size.width(), size.height()));
  p.end();
  return img;
}

void savePng(const Figure& figure, const std::filesystem::path& path, QSize size, double dpr) {
  const QImage img = renderImage(figure, size, dpr);
  if (!img.save(qpath(path), "PNG")) throw Error(path.string() + ": cannot write the PNG file");
}

void savePdf(const Figure& figure, const std::filesystem::path& path, QSize size, const QString& title) {
  size = effective(figure, size);
  {
    QFile probe(qpath(path));
    if (!probe.open(QIODevice::WriteOnly)) throw Error(path.string() + ": cannot write the PDF file (" + probe.errorString().toStdString() + ")");
  }
  QPdfWriter pdf(qpath(path));
  pdf.setCreator(QStringLiteral("SpudLab " SPUDLAB_VERSION));
  if (!title.isEmpty()) pdf.setTitle(title);
  pdf.setResolution(300);
  // One layout px = 1/96 in, so the page is the image's size at 96 dpi.
  pdf.setPageSize(QPageSize(QSizeF(size.width() / 96.0 * 25.4, size.height() / 96.0 * 25.4), QPageSize::Millimeter));
  pdf.setPageMargins(QMarginsF(0, 0, 0, 0));
  QPainter p;
  if (!p.begin(&pdf)) throw Error(path.string() + ": cannot start the PDF painter");
  const double scale = pdf.width() / static_cast<double>(size.width());
  p.scale(scale, scale);
  p.setRenderHint(QPainter::Antialiasing, true);
  figure.draw(p, QRectF(0, 0, size.width(), size.height()));
  if (!p.end()) throw Error(path.string() + ": the PDF file could not be completed");
}

void saveFigure(const Figure& figure, const std::filesystem::path& path, QSize size) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".png") return savePng(figure, path, size);
  if (ext == ".pdf") return savePdf(figure, path, size);
  throw InputError(path.string(), "unknown plot file type '" + ext + "' (use .png or .pdf)");
}

}  // namespace spud::plot
