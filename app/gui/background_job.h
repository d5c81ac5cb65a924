#pragma once
// Long work off the GUI thread: a BackgroundJob runs a function on its own QThread and
// reports progress(fraction, text), then finished() or failed(message). The GUI never
// calls processEvents; it stays responsive because nothing long runs on its thread.
//
// Thread safety: the work function runs on the worker thread and must only touch data it
// owns (capture results through a shared_ptr and read them in the finished() slot: the
// queued signal is delivered after the write, through Qt's event queue, which orders
// them). Progress reports are throttled to 20 per second. cancel() sets an atomic flag
// the work function polls through JobContext::cancelled().
#include <QObject>
#include <QString>
#include <QThread>
#include <atomic>
#include <functional>
#include <memory>

namespace spud::gui {

class JobContext {
 public:
  // Reports progress (0..1) and what is being done; throttled, safe from the worker.
  void report(double fraction, const QString& text);
  bool cancelled() const { return cancel_->load(); }

 private:
  friend class JobWorker;
  std::function<void(double, const QString&)> emit_;
  std::shared_ptr<std::atomic<bool>> cancel_;
  qint64 lastMs_ = -1000;
};

using JobFunction = std::function<void(JobContext&)>;

// Internal: the QObject that lives on the worker thread.
class JobWorker : public QObject {
  Q_OBJECT
 public:
  JobWorker(JobFunction work, std::shared_ptr<std::atomic<bool>> cancel);
 public slots:
  void run();
 signals:
  void progress(double fraction, const QString& text);
  void done(bool ok, const QString& message);

 private:
  JobFunction work_;
  std::shared_ptr<std::atomic<bool>> cancel_;
};

class BackgroundJob : public QObject {
  Q_OBJECT
 public:
  explicit BackgroundJob(QObject* parent = nullptr);
  ~BackgroundJob() override;  // cancels and waits for the thread

  // Starts `work`; returns false (and does nothing) while a previous job runs.
  bool start(const QString& name, JobFunction work);
  void cancel();
  bool running() const { return thread_ != nullptr; }
  QString name() const { return name_; }

 signals:
  void started(const QString& name);
  void progress(double fraction, const QString& text);
  void finished();
  void failed(const QString& message);

 private:
  void onDone(bool ok, const QString& message);
  QThread* thread_ = nullptr;
  std::shared_ptr<std::atomic<bool>> cancel_;
  QString name_;
};

}  // namespace spud::gui
