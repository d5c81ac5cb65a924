// spudlab: the SpudLab desktop application.
//   spudlab [SESSION_FOLDER]
//   spudlab --screenshots DIR [--scope CSV] [SESSION_FOLDER]   (pictures of every page)
//   --palette light|dark|system                                (colours; system by default)
#include <QApplication>
#include <QCommandLineParser>
#include <QTimer>
#include <cstdio>

#include "app/gui/main_window.h"
#include "app/gui/palette.h"
#include "app/gui/screenshot_tour.h"

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  QApplication::setOrganizationName("SpudLab");
  QApplication::setApplicationName("spudlab");
  QApplication::setApplicationVersion(SPUDLAB_VERSION);
  QCommandLineParser cli;
  cli.setApplicationDescription("SpudLab: support fixity of jack-up model tests");
  cli.addHelpOption();
  cli.addVersionOption();
  cli.addPositionalArgument("session", "session folder or session.json to open");
  QCommandLineOption shots("screenshots", "save a picture of each page into DIR and quit", "DIR");
  QCommandLineOption scope("scope", "scope CSV to import for the Import page picture", "CSV");
  QCommandLineOption palette("palette", "colours: light, dark or system (the platform's; the default)", "NAME", "system");
  cli.addOption(shots);
  cli.addOption(scope);
  cli.addOption(palette);
  cli.process(app);
  if (!spud::gui::applyPalette(app, cli.value(palette))) {
    std::fprintf(stderr, "spudlab: --palette must be light, dark or system, not '%s'\n", qPrintable(cli.value(palette)));
    return 2;
  }

  spud::gui::MainWindow w;
  const bool tour = cli.isSet(shots);
  w.setInteractive(!tour);
  if (!cli.positionalArguments().isEmpty() && !w.openSession(cli.positionalArguments().front()) && tour) return 1;
  w.show();
  if (!tour) QTimer::singleShot(0, &w, &spud::gui::MainWindow::offerRecovery);  // after a crash: the autosave
  if (tour) {
    auto* t = new spud::gui::ScreenshotTour(&w, cli.value(shots), cli.value(scope));
    QObject::connect(t, &spud::gui::ScreenshotTour::done, &app, &QApplication::exit);
    t->start();
  }
  return app.exec();
}
