#include "app/gui/background_job.h"

#include <QDateTime>
#include <exception>

namespace spud::gui {

void JobContext::report(double fraction, const QString& text) {
  const qint64 now = QDateTime::currentMSecsSinceEpoch();
  if (fraction < 1.0 && now - lastMs_ < 50) return;
  lastMs_ = now;
  if (emit_) emit_(fraction, text);
}

JobWorker::JobWorker(JobFunction work, std::shared_ptr<std::atomic<bool>> cancel)
    : work_(std::move(work)), cancel_(std::move(cancel)) {}

void JobWorker::run() {
  JobContext ctx;
  ctx.cancel_ = cancel_;
  ctx.emit_ = [this](double f, const QString& t) { emit progress(f, t); };
  // Every exception becomes failed(): nothing escapes into Qt's event loop.
  try {
    work_(ctx);
    if (cancel_->load()) emit done(false, tr("Cancelled."));
    else emit done(true, {});
  } catch (const std::exception& e) {
    emit done(false, QString::fromStdString(e.what()));
  } catch (...) {
    emit done(false, tr("Unknown error in background job."));
  }
}

BackgroundJob::BackgroundJob(QObject* parent) : QObject(parent) {}

BackgroundJob::~BackgroundJob() {
  if (thread_) {
    cancel_->store(true);
    thread_->quit();
    thread_->wait();
    delete thread_;  // was leaked when a job outlived its owner (LeakSanitizer, gui_window_test)
  }
}

bool BackgroundJob::start(const QString& name, JobFunction work) {
  if (thread_) return false;
  name_ = name;
  cancel_ = std::make_shared<std::atomic<bool>>(false);
  thread_ = new QThread;
  auto* worker = new JobWorker(std::move(work), cancel_);
  worker->moveToThread(thread_);
  connect(thread_, &QThread::started, worker, &JobWorker::run);
  connect(worker, &JobWorker::progress, this, &BackgroundJob::progress);
  connect(worker, &JobWorker::done, this, &BackgroundJob::onDone);
  connect(thread_, &QThread::finished, worker, &QObject::deleteLater);
  thread_->start();
  emit started(name);
  return true;
}

void BackgroundJob::cancel() {
  if (cancel_) cancel_->store(true);
}

void BackgroundJob::onDone(bool ok, const QString& message) {
  // The worker has returned from run(). Stop the thread's event loop and wait for it so
  // that the next start() finds no thread (short: the loop only has to exit). quit() is
  // called here, not through a queued connection to the QThread object (which lives on
  // this thread: its quit would be delivered after this slot, and wait() would block).
  if (thread_) {
    thread_->quit();
    thread_->wait();
    delete thread_;
    thread_ = nullptr;
  }
  if (ok) emit finished();
  else emit failed(message);
}

}  // namespace spud::gui
