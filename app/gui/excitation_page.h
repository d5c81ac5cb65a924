#pragma once
// Excitation page: the drive-signal settings (type, band, rate, length, tail, seed,
// level, crest limit, ramps, format), generation of the set (ten files by default) in a
// background job with progress, the file list with each file's levels, a time + PSD
// preview of the selected file, and writing the set (WAV + sidecar) to a folder.
#include <QWidget>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "acquisition/excitation/excitation_generator.h"
#include "acquisition/excitation/excitation_options.h"

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QProgressBar;
class QPushButton;
class QSpinBox;

namespace spud::gui {

class BackgroundJob;
class PlotWidget;
class SessionDocument;

class ExcitationPage : public QWidget {
  Q_OBJECT
 public:
  ExcitationPage(SessionDocument* doc, QWidget* parent = nullptr);

  acq::ExcitationOptions options() const;  // throws spud::InputError naming the field
  void generate();                          // starts the background generation
  void writeTo(const QString& folder, bool overwrite);
  BackgroundJob* job() const { return job_; }
  const std::vector<acq::Excitation>& generated() const { return generated_; }
  QListWidget* fileList() const { return files_; }
  PlotWidget* preview() const { return preview_; }
  QString statusText() const;

 signals:
  void generationFinished();
  void writeFinished(const QString& folder);

 private:
  // options(), or none after the status line has said why the form is refused.
  std::optional<acq::ExcitationOptions> optionsOrShowWhy();
  void showPreview(int index);
  void chooseFolderAndWrite();
  void setBusy(bool busy);

  SessionDocument* doc_;
  BackgroundJob* job_;
  QComboBox *type_, *format_;
  QDoubleSpinBox *bandLow_, *bandHigh_, *rms_, *crest_, *ramp_;
  QSpinBox *rate_, *samples_, *tail_, *count_, *periods_;
  QLineEdit* seed_;
  QPushButton *generateB_, *writeB_, *cancelB_;
  QProgressBar* progress_;
  QLabel* status_;
  QListWidget* files_;
  PlotWidget* preview_;
  std::vector<acq::Excitation> generated_;
  acq::ExcitationOptions generatedOptions_;
  std::function<void()> onFinished_;  // what to do when the running job finishes
};

}  // namespace spud::gui
