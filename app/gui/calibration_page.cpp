#include "app/gui/calibration_page.h"

#include <QTabWidget>
#include <QVBoxLayout>

#include "app/gui/impact_panel.h"
#include "app/gui/model_calibration_panel.h"
#include "app/gui/session_document.h"
#include "app/gui/static_test_panel.h"

namespace spud::gui {

CalibrationPage::CalibrationPage(SessionDocument* doc, QWidget* parent) : QWidget(parent), doc_(doc) {
  springs_ = new StaticTestPanel(StaticTest::Springs);
  legs_ = new StaticTestPanel(StaticTest::Legs);
  impact_ = new ImpactPanel;
  model_ = new ModelCalibrationPanel(doc_);
  tabs_ = new QTabWidget;
  tabs_->setObjectName("calibrationTabs");
  tabs_->addTab(springs_, tr("Spring supports"));
  tabs_->setTabToolTip(0, tr("Static test of the spring supports (static/springs.csv): rotational stiffness K, N m/rad"));
  tabs_->addTab(legs_, tr("Leg sway"));
  tabs_->setTabToolTip(1, tr("Dead-weight sway test of the legs (static/legs.csv): sway stiffness k, N/m"));
  tabs_->addTab(impact_, tr("Impact tests"));
  tabs_->setTabToolTip(2, tr("Hammer tests: natural frequencies (Hz) and damping ratios"));
  tabs_->addTab(model_, tr("Model calibration"));
  tabs_->setTabToolTip(3, tr("The rig's joint stiffness fitted to the sway stiffness and the natural frequencies"));
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(tabs_);
  connect(doc_, &SessionDocument::sessionReplaced, this, &CalibrationPage::reload);
  connect(doc_, &SessionDocument::rigChanged, model_, &ModelCalibrationPanel::rigChanged);
  // Peaks picked on the spectrum are session edits (undoable); every consumer re-reads them.
  connect(impact_, &ImpactPanel::peakHintsChosen, doc_,
          [this](const std::vector<double>& h, const QString& what) { doc_->setImpactPeakHints(h, what); });
  // Picked peaks or hammer records changed: the impact analysis and the model
  // calibration that uses its frequencies see other measurements.
  const auto impactMeasurementsChanged = [this] {
    impact_->showSession(doc_->session());
    model_->sessionReplaced();
  };
  connect(doc_, &SessionDocument::impactPeaksChanged, this, impactMeasurementsChanged);
  connect(doc_, &SessionDocument::impactTestsChanged, this, impactMeasurementsChanged);
  reload();
}

void CalibrationPage::reload() {
  const Session& s = doc_->session();
  springs_->showSession(s);
  legs_->showSession(s);
  impact_->showSession(s);
  model_->sessionReplaced();
}

}  // namespace spud::gui
