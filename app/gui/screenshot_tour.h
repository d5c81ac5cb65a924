#pragma once
// The screenshot tour (spudlab --screenshots DIR): opens a session, visits each page once
// its background work has finished and saves a picture of the window per page
// (DIR/<page>.png). Under an X server (Xvfb) the picture is the X server's own capture
// of the window; under the offscreen platform it is QWidget::grab(). Sequenced by
// signals and timers, never by processEvents.
#include <QObject>
#include <QString>

namespace spud::gui {

class MainWindow;

class ScreenshotTour : public QObject {
  Q_OBJECT
 public:
  // `scopeCsv` (optional) is imported for the Import page; `excitationFolder` (optional)
  // receives the generated set so that the Excitation page shows a written set.
  ScreenshotTour(MainWindow* window, QString outDir, QString scopeCsv);
  void start();

 signals:
  void done(int exitCode);

 private:
  void step();
  void shoot(const QString& name);
  void show(const QString& page);
  MainWindow* w_;
  QString out_, scope_;
  int stage_ = 0;
};

}  // namespace spud::gui
