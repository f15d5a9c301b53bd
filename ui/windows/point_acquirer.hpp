// Acquires one point on a worker thread and reports progress and the result as Qt signals.
#pragma once

#include <QObject>
#include <QString>
#include <QVector>
#include <functional>
#include <memory>
#include <stop_token>
#include <thread>

#include "daq/device.hpp"
#include "daq/point.hpp"

namespace tl::ui {

// The GUI thread never waits for a device: acquire() returns at once; the signals arrive in
// the thread this object lives in. One point at a time.
class PointAcquirer : public QObject {
  Q_OBJECT
 public:
  explicit PointAcquirer(QObject* parent = nullptr);
  ~PointAcquirer() override;  // cancels a point in progress and waits for the thread

  // Starts Device::acquire(stop, progress) on a new thread with the device's current
  // configuration; the device must outlive the point. Returns false when a point is already
  // in progress. A custom job (e.g. a session's "take a point") may replace the plain acquire.
  using Job = std::function<daq::Point(std::stop_token, const daq::ProgressCallback&)>;
  bool acquire(daq::Device& device);
  bool run(Job job);

  // Asks the point in progress to stop; it ends with failed(..., cancelled = true).
  void cancel();
  bool busy() const { return busy_; }

 signals:
  void progress(qulonglong scans_done, qulonglong scans_total, QVector<double> last_scan_v);
  void finished(std::shared_ptr<const daq::Point> point);
  // A plain-language message (the device's words and what to do); cancelled when asked to stop.
  void failed(QString message, bool cancelled);

 private:
  void join();
  std::jthread thread_;
  bool busy_ = false;
};

}  // namespace tl::ui
