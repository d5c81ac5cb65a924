#include "app/gui/screenshot_tour.h"

#include <QCoreApplication>
#include <QDir>
#include <QGuiApplication>
#include <QPixmap>
#include <QScreen>
#include <QTimer>
#include <QWindow>

#include "app/gui/background_job.h"
#include <QCoreApplication>

#include "app/gui/campaign_page.h"
#include "app/gui/excitation_page.h"
#include "app/gui/import_page.h"
#include "app/gui/main_window.h"
#include "app/gui/modes_page.h"

namespace spud::gui {

ScreenshotTour::ScreenshotTour(MainWindow* window, QString outDir, QString scopeCsv)
    : QObject(window), w_(window), out_(std::move(outDir)), scope_(std::move(scopeCsv)) {}

void ScreenshotTour::start() {
  QDir().mkpath(out_);
  connect(w_->excitationPage(), &ExcitationPage::generationFinished, this, [this] { QTimer::singleShot(300, this, &ScreenshotTour::step); });
  connect(w_->importPage(), &ImportPage::imported, this, [this] { QTimer::singleShot(300, this, &ScreenshotTour::step); });
  connect(w_->campaignPage(), &CampaignPage::finished, this, [this] { QTimer::singleShot(500, this, &ScreenshotTour::step); });
  connect(w_->importPage(), &ImportPage::importFailed, this, [this] { QTimer::singleShot(300, this, &ScreenshotTour::step); });
  QTimer::singleShot(800, this, &ScreenshotTour::step);
}

void ScreenshotTour::shoot(const QString& name) {
  QPixmap pix;
  if (QGuiApplication::platformName() == "xcb" && w_->windowHandle())
    pix = w_->windowHandle()->screen()->grabWindow(w_->winId());  // the X server's pixels
  else
    pix = w_->grab();
  pix.save(QDir(out_).filePath(name + ".png"));
}

void ScreenshotTour::step() {
  switch (stage_++) {
    case 0:
      w_->showPage(0);
      QTimer::singleShot(300, this, [this] { shoot("session"); step(); });
      break;
    case 1:
      w_->showPage(1);
      QTimer::singleShot(300, this, [this] { shoot("rig"); step(); });
      break;
    case 2:
      w_->showPage(2);
      w_->excitationPage()->generate();  // continues on generationFinished
      break;
    case 3:
      shoot("excitation");
      if (scope_.isEmpty()) {
        ++stage_;
        step();
      } else {
        w_->showPage(3);
        w_->importPage()->openFile(scope_);  // continues on imported
      }
      break;
    case 4:
      shoot("import");
      step();
      break;
    case 5:
      w_->showPage(4);
      QTimer::singleShot(500, this, [this] { shoot("modes"); step(); });
      break;
    case 6:
      // A quick campaign (a few seconds) so that the page shows its steps and the report.
      w_->showPage(static_cast<int>(w_->pageNames().indexOf("Campaign")));
      w_->campaignPage()->setQuickRun(true);
      w_->campaignPage()->setReportFolder(QDir::temp().filePath("spudlab-tour-report-" + QString::number(QCoreApplication::applicationPid())));
      if (!w_->campaignPage()->start()) step();  // else continues on finished
      break;
    case 7:
      shoot("campaign");
      step();
      break;
    default:
      emit done(0);
  }
}

}  // namespace spud::gui
