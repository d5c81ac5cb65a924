#include "app/gui/screenshot_tour.h"

#include <QCoreApplication>
#include <QDir>
#include <QGuiApplication>
#include <QPixmap>
#include <QScreen>
#include <QTimer>
#include <QWindow>

#include "app/gui/background_job.h"
#include "app/gui/campaign_page.h"
#include "app/gui/diagnosis_page.h"
#include "app/gui/excitation_page.h"
#include "app/gui/identification_page.h"
#include "app/gui/import_page.h"
#include "app/gui/main_window.h"
#include "app/gui/modes_page.h"
#include "app/gui/session_document.h"

namespace spud::gui {

ScreenshotTour::ScreenshotTour(MainWindow* window, QString outDir, QString scopeCsv)
    : QObject(window), w_(window), out_(std::move(outDir)), scope_(std::move(scopeCsv)) {}

void ScreenshotTour::start() {
  QDir().mkpath(out_);
  connect(w_->excitationPage(), &ExcitationPage::generationFinished, this, [this] { QTimer::singleShot(300, this, &ScreenshotTour::step); });
  connect(w_->importPage(), &ImportPage::imported, this, [this] { QTimer::singleShot(300, this, &ScreenshotTour::step); });
  connect(w_->identificationPage(), &IdentificationPage::runEnded, this, [this] { QTimer::singleShot(300, this, &ScreenshotTour::step); });
  connect(w_->diagnosisPage(), &DiagnosisPage::finished, this, [this] { QTimer::singleShot(300, this, &ScreenshotTour::step); });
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

void ScreenshotTour::show(const QString& page) { w_->showPage(static_cast<int>(w_->pageNames().indexOf(page))); }

void ScreenshotTour::step() {
  switch (stage_++) {
    case 0:
      show("Session");
      QTimer::singleShot(300, this, [this] { shoot("session"); step(); });
      break;
    case 1:
      show("Rig");
      QTimer::singleShot(300, this, [this] { shoot("rig"); step(); });
      break;
    case 2:
      show("Excitation");
      w_->excitationPage()->generate();  // continues on generationFinished
      break;
    case 3:
      shoot("excitation");
      if (scope_.isEmpty()) {
        ++stage_;
        step();
      } else {
        show("Import");
        w_->importPage()->openFile(scope_);  // continues on imported
      }
      break;
    case 4:
      shoot("import");
      step();
      break;
    case 5:
      // The static fits are immediate; the impact analysis runs in the background.
      show("Calibration");
      QTimer::singleShot(3000, this, [this] { shoot("calibration"); step(); });
      break;
    case 6:
      show("Modes");
      QTimer::singleShot(500, this, [this] { shoot("modes"); step(); });
      break;
    case 7: {
      // A short identification (seconds) so that the live plots and the table are filled.
      show("Identification");
      IdentificationSettings s;
      s.time = false;
      s.runs = 3;
      s.generations = 30;
      s.records = {};
      for (const DynamicTestSpec& t : w_->document()->session().dynamicTests)
        if (s.records.size() < 3) s.records.push_back(t.label);
      w_->identificationPage()->setSettings(s);
      if (s.records.empty() || !w_->identificationPage()->start()) step();  // else continues on runEnded
      break;
    }
    case 8:
      shoot("identification");
      show("Diagnosis");
      w_->diagnosisPage()->setEffects({"leg_hull_joint", "sensor_mass"});
      w_->diagnosisPage()->setFolds(2);
      if (!w_->diagnosisPage()->start()) step();  // else continues on finished
      break;
    case 9:
      shoot("diagnosis");
      // A quick campaign (a few seconds) so that the page shows its steps and the report.
      show("Campaign");
      w_->campaignPage()->setQuickRun(true);
      w_->campaignPage()->setReportFolder(QDir::temp().filePath("spudlab-tour-report-" + QString::number(QCoreApplication::applicationPid())));
      if (!w_->campaignPage()->start()) step();  // else continues on finished
      break;
    case 10:
      shoot("campaign");
      step();
      break;
    default:
      emit done(0);
  }
}

}  // namespace spud::gui
