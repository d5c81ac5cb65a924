#pragma once
// Calibration page: the session's static tests (spring supports, leg sway), its impact
// tests and the model calibration, each showing the numbers the matching `spudlab-cli
// calibrate springs|legs`, `impact --session` and `calibrate model --dry-run` give.
// Reloads when the session is replaced; the model calibration's results are dropped when
// the rig changes (they were for the rig before).
#include <QWidget>

class QTabWidget;

namespace spud::gui {

class ImpactPanel;
class ModelCalibrationPanel;
class SessionDocument;
class StaticTestPanel;

class CalibrationPage : public QWidget {
  Q_OBJECT
 public:
  explicit CalibrationPage(SessionDocument* doc, QWidget* parent = nullptr);

  StaticTestPanel* springsPanel() const { return springs_; }
  StaticTestPanel* legsPanel() const { return legs_; }
  ImpactPanel* impactPanel() const { return impact_; }
  ModelCalibrationPanel* modelPanel() const { return model_; }
  QTabWidget* tabs() const { return tabs_; }

 private:
  void reload();
  SessionDocument* doc_;
  QTabWidget* tabs_;
  StaticTestPanel* springs_;
  StaticTestPanel* legs_;
  ImpactPanel* impact_;
  ModelCalibrationPanel* model_;
};

}  // namespace spud::gui
