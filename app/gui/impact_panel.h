#pragma once
// The impact tests of the calibration page: the session's hammer records (impact_tests),
// analysed as `spudlab-cli impact --session` analyses them (the first entry: every record
// together, the CLI's numbers) and each record on its own. For the selected entry: the
// averaged spectrum with the picked peaks marked, and each peak's natural frequency and
// damping ratio. The import and the analysis run in a background job.
#include <QString>
#include <QWidget>
#include <memory>
#include <optional>
#include <vector>

#include "calibration/impact/impact_analysis.h"
#include "core/session/session.h"

class QLabel;
class QListWidget;
class QTableWidget;

namespace spud::gui {

class BackgroundJob;
class PlotWidget;

class ImpactPanel : public QWidget {
  Q_OBJECT
 public:
  explicit ImpactPanel(QWidget* parent = nullptr);

  // Analyses the session's impact records in the background, or shows the placeholder
  // saying the session has none.
  void showSession(const Session& s);

  // One entry of the record list: every record together (entry 0) or one record.
  struct Entry {
    QString label;
    std::optional<cal::ImpactSummary> summary;
    QString error;  // the analysis' message when it failed on this entry
  };
  const std::vector<Entry>& entries() const { return entries_; }
  void selectEntry(int index);

  BackgroundJob* job() const { return job_; }
  QListWidget* recordList() const { return records_; }
  PlotWidget* spectrumPlot() const { return spectrum_; }
  QTableWidget* peakTable() const { return peaks_; }
  QString statusText() const;
  QString placeholderText() const;

  // Moves the picked peak nearest to `hz` there (a click on the spectrum) and asks for the
  // session's picks to become the shown entry's peaks so moved (peakHintsChosen). False
  // when nothing is shown.
  bool pickPeakAt(double hz);
  // A drag on the spectrum: the pick nearest to `fromHz` moves to `toHz`.
  bool movePeak(double fromHz, double toHz);

 signals:
  void analysed(bool ok);
  // The technician's picks (Hz) for the session; empty: back to the automatic search.
  void peakHintsChosen(const std::vector<double>& hintsHz, const QString& what);

 private:
  void showEntry(int index);
  void showPlaceholder(const QString& text);
  BackgroundJob* job_;
  QLabel* status_;
  QListWidget* records_;
  PlotWidget* spectrum_;
  QTableWidget* peaks_;
  int shown_ = -1;
  double pressedHz_ = 0.0;  // where a drag on the spectrum started
  std::vector<double> sessionHints_;  // the picks of the session shown
  QLabel* warnings_;
  std::vector<Entry> entries_;
  std::shared_ptr<std::vector<Entry>> pending_;
  std::optional<Session> queued_;  // a session shown while the previous analysis ran
};

}  // namespace spud::gui
