// Issue 9: "dark and light palettes readable". Each status colour the pages put on text
// (error, warning, good, muted) must reach WCAG AA contrast (4.5:1) against the window and
// the base (table, list) background of both palettes, the palettes' own text 7:1; and a
// page drawn under the dark palette shows its error text in the dark palette's colour.
#include <QApplication>
#include <QLabel>
#include <QTest>

#include "app/gui/main_window.h"
#include "app/gui/palette.h"
#include "app/gui/rig_page.h"
#include "app/gui/status_text.h"

using spud::gui::contrastRatio;
using spud::gui::StatusTone;

class PaletteTest : public QObject {
  Q_OBJECT

 private slots:
  void contrastRatioIsTheWcagFormula() {
    QCOMPARE(contrastRatio(Qt::black, Qt::white), 21.0);
    QCOMPARE(contrastRatio(Qt::white, Qt::white), 1.0);
    // WCAG's reference grey: #767676 on white is 4.54:1.
    QVERIFY(std::abs(contrastRatio(QColor(0x76, 0x76, 0x76), Qt::white) - 4.54) < 0.01);
  }

  void everyStatusColourReadsOnBothPalettes() {
    for (const auto& [name, palette] : {std::pair{"light", spud::gui::lightPalette()}, std::pair{"dark", spud::gui::darkPalette()}}) {
      for (const auto role : {QPalette::Window, QPalette::Base, QPalette::AlternateBase}) {
        const QColor bg = palette.color(role);
        QVERIFY2(contrastRatio(palette.color(QPalette::Text), bg) >= 7.0, name);
        QVERIFY2(contrastRatio(palette.color(QPalette::WindowText), bg) >= 7.0, name);
        for (const auto tone : {StatusTone::Error, StatusTone::Warning, StatusTone::Good, StatusTone::Muted}) {
          const double c = contrastRatio(spud::gui::statusColour(tone, palette), bg);
          QVERIFY2(c >= 4.5, qPrintable(QString("%1 palette, tone %2, background role %3: contrast %4")
                                            .arg(name)
                                            .arg(static_cast<int>(tone))
                                            .arg(static_cast<int>(role))
                                            .arg(c)));
        }
      }
    }
  }

  void pagesFollowTheActivePalette() {
    auto& app = *qApp;
    QVERIFY(spud::gui::applyPalette(app, "dark"));
    QVERIFY(!spud::gui::applyPalette(app, "purple"));
    const QColor darkError = spud::gui::statusColour(StatusTone::Error, spud::gui::darkPalette());
    QVERIFY(spud::gui::errorHtml("x < y").contains(darkError.name()));
    QVERIFY(spud::gui::errorHtml("x < y").contains("x &lt; y"));
    // The rig page's error line, made under the dark palette, is drawn in its error colour.
    spud::gui::MainWindow w;
    w.setInteractive(false);
    auto* error = w.rigPage()->findChild<QLabel*>("rigError");
    QVERIFY(error);
    QCOMPARE(error->palette().color(QPalette::WindowText), darkError);
    QVERIFY(spud::gui::applyPalette(app, "light"));
  }
};

QTEST_MAIN(PaletteTest)
#include "palette_test.moc"
