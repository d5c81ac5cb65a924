#include "app/plot/render.h"

#include <QBuffer>
#include <QGuiApplication>
#include <QPageSize>
#include <QPdfWriter>
#include <algorithm>
#include <cctype>

#include "core/util/atomic_file.h"
#include "core/util/error.h"

namespace spud::plot {

namespace {

QSize effective(const Figure& f, QSize s) { return s.isValid() && !s.isEmpty() ? s : f.preferredSize(); }


}  // namespace

void ensureOffscreenGuiApplication() {
  if (QGuiApplication::instance()) return;
  qputenv("QT_QPA_PLATFORM", "offscreen");
  static int argc = 1;
  static char name[] = "spudlab-cli";
  static char* argv[] = {name, nullptr};
  static QGuiApplication app(argc, argv);
}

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

// Both formats are encoded in memory and written atomically (temporary file, fsync,
// rename): a kill leaves the previous figure or the new one, never half a file.
void savePng(const Figure& figure, const std::filesystem::path& path, QSize size, double dpr) {
  const QImage img = renderImage(figure, size, dpr);
  QByteArray bytes;
  QBuffer buffer(&bytes);
  buffer.open(QIODevice::WriteOnly);
  if (!img.save(&buffer, "PNG")) throw Error(path.string() + ": the PNG could not be encoded");
  writeFileAtomically(path, std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())));
}

void savePdf(const Figure& figure, const std::filesystem::path& path, QSize size, const QString& title) {
  size = effective(figure, size);
  QByteArray bytes;
  QBuffer buffer(&bytes);
  buffer.open(QIODevice::WriteOnly);
  {
    QPdfWriter pdf(&buffer);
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
  }  // the writer finishes the document when destroyed
  writeFileAtomically(path, std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())));
}

void saveFigure(const Figure& figure, const std::filesystem::path& path, QSize size) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".png") return savePng(figure, path, size);
  if (ext == ".pdf") return savePdf(figure, path, size);
  throw InputError(path.string(), "unknown plot file type '" + ext + "' (use .png or .pdf)");
}

}  // namespace spud::plot
