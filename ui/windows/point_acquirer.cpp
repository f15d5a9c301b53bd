// Runs the acquisition job on a std::jthread and queues its reports to the GUI thread.
#include "ui/windows/point_acquirer.hpp"

#include <QMetaObject>
#include <QPointer>
#include <exception>

#include "daq/errors.hpp"

namespace tl::ui {

PointAcquirer::PointAcquirer(QObject* parent) : QObject(parent) {
  qRegisterMetaType<std::shared_ptr<const daq::Point>>("std::shared_ptr<const daq::Point>");
  qRegisterMetaType<QVector<double>>("QVector<double>");
}

PointAcquirer::~PointAcquirer() {
  cancel();
  join();
}

void PointAcquirer::join() {
  if (thread_.joinable()) thread_.join();
}

void PointAcquirer::cancel() {
  if (thread_.joinable()) thread_.request_stop();
}

bool PointAcquirer::acquire(daq::Device& device) {
  daq::Device* d = &device;
  return run([d](std::stop_token stop, const daq::ProgressCallback& progress) {
    return d->acquire(stop, progress);
  });
}

bool PointAcquirer::run(Job job) {
  if (busy_) return false;
  join();  // the previous thread has already reported; this only reaps it
  busy_ = true;
  QPointer<PointAcquirer> self(this);
  thread_ = std::jthread([this, self, job = std::move(job)](std::stop_token stop) {
    // Reports go through the event loop of this object's thread (queued), never call into
    // widgets from here.
    const daq::ProgressCallback on_progress = [this](const daq::Progress& p) {
      QVector<double> scan(p.last_scan_v.begin(), p.last_scan_v.end());
      emit progress(p.scans_done, p.scans_total, scan);
    };
    auto done = [this, self](auto&& f) {
      QMetaObject::invokeMethod(
          this,
          [self, f = std::forward<decltype(f)>(f)] {
            if (!self) return;
            self->busy_ = false;
            f();
          },
          Qt::QueuedConnection);
    };
    try {
      auto point = std::make_shared<const daq::Point>(job(stop, on_progress));
      done([this, point] { emit finished(point); });
    } catch (const daq::AcquisitionError& e) {
      const bool cancelled = e.kind() == daq::ErrorKind::Cancelled;
      const QString msg = QString::fromStdString(e.what());
      done([this, msg, cancelled] { emit failed(msg, cancelled); });
    } catch (const std::exception& e) {
      const QString msg = QString::fromStdString(e.what());
      const bool cancelled = stop.stop_requested();
      done([this, msg, cancelled] { emit failed(msg, cancelled); });
    }
  });
  return true;
}

}  // namespace tl::ui
