#pragma once
// Modes page: natural frequencies of the complete structure (table) and the shape of the
// selected mode drawn over the undeformed frame. The modal analysis runs in a background
// job whenever the rig changes.
#include <QWidget>
#include <memory>

#include "core/analysis/modal.h"
#include "core/model/frame_model.h"

class QLabel;
class QTableWidget;

namespace spud::gui {

class BackgroundJob;
class PlotWidget;
class SessionDocument;

class ModesPage : public QWidget {
  Q_OBJECT
 public:
  ModesPage(SessionDocument* doc, QWidget* parent = nullptr);
  void recompute();
  BackgroundJob* job() const { return job_; }
  QTableWidget* table() const { return table_; }
  PlotWidget* shapePlot() const { return plot_; }
  int modeCount() const;

 signals:
  void computed();

 private:
  void showMode(int k);
  struct Result {
    FrameModel model;
    ModalResult modes;
  };
  SessionDocument* doc_;
  BackgroundJob* job_;
  QTableWidget* table_;
  QLabel* status_;
  PlotWidget* plot_;
  std::shared_ptr<Result> result_;
  bool again_ = false;
};

}  // namespace spud::gui
