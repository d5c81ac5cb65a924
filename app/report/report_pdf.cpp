#include "app/report/report_pdf.h"

#include <QBuffer>
#include <QImage>
#include <QTextBlock>
#include <QTextCursor>
#include <QTextFragment>
#include <QTextImageFormat>
#include <QPageLayout>
#include <QPageSize>
#include <QPdfWriter>
#include <QTextDocument>
#include <QUrl>

#include "core/util/atomic_file.h"
#include "core/util/error.h"

namespace spud::report {
namespace {

// The figures are drawn 900-1000 layout px wide for the screen; an A4 column is ~680. The
// HTML's max-width CSS means nothing to QTextDocument, so each image is scaled down here.
void fitImagesToWidth(QTextDocument& doc, double width) {
  for (QTextBlock b = doc.begin(); b.isValid(); b = b.next())
    for (auto it = b.begin(); !it.atEnd(); ++it) {
      const QTextFragment frag = it.fragment();
      if (!frag.charFormat().isImageFormat()) continue;
      QTextImageFormat img = frag.charFormat().toImageFormat();
      const QImage pixels = doc.resource(QTextDocument::ImageResource, QUrl(img.name())).value<QImage>();
      if (pixels.isNull() || pixels.width() <= width) continue;
      img.setWidth(width);
      img.setHeight(pixels.height() * width / pixels.width());
      QTextCursor c(&doc);
      c.setPosition(frag.position());
      c.setPosition(frag.position() + frag.length(), QTextCursor::KeepAnchor);
      c.setCharFormat(img);
    }
}

}  // namespace

void writeReportPdf(const std::string& html, const std::filesystem::path& folder, const std::string& pdfName,
                    const std::string& title) {
  QByteArray bytes;
  {
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    QPdfWriter pdf(&buffer);
    pdf.setTitle(QString::fromStdString(title));
    pdf.setCreator("SpudLab");
    pdf.setPageSize(QPageSize(QPageSize::A4));
    pdf.setPageMargins(QMarginsF(15, 15, 15, 15), QPageLayout::Millimeter);
    pdf.setResolution(150);
    QTextDocument doc;
    // Relative <img src="figures/x.png"> resolve against the report folder; the trailing
    // slash makes it a folder URL.
    doc.setBaseUrl(QUrl::fromLocalFile(QString::fromStdString((folder / "").string())));
    doc.setHtml(QString::fromStdString(html));
    // One layout px = 1/96 in on the page, as the figures' PDF pages (app/plot/render.h).
    const QSizeF page = pdf.pageLayout().paintRectPixels(pdf.resolution()).size() * (96.0 / pdf.resolution());
    doc.setPageSize(page);
    fitImagesToWidth(doc, page.width() - 2 * doc.documentMargin());
    doc.print(&pdf);
  }
  if (bytes.isEmpty()) throw Error("the PDF writer produced nothing for " + (folder / pdfName).string());
  writeFileAtomically(folder / pdfName, std::string_view(bytes.constData(), static_cast<size_t>(bytes.size())));
}

}  // namespace spud::report
