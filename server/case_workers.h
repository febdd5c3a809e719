// The workers of the daemon: threads that claim queued cases from the store and run them
// with the same runner as the command line (runner.h), writing samples to the store in
// batches (every ~100 ms or 256 rows, whichever comes first) so the streams see them live
// without one transaction per step.
//
// Cancellation is cooperative: the runner's progress callback returns false once the case
// is cancelled, and the worker marks it cancelled. On stop() (SIGTERM) the running cases
// stop the same way but go back to queued, their partial samples removed, so the next start
// runs them again from the beginning.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "db/store.h"
#include "server/event_hub.h"
#include "server/metrics.h"

namespace aeroel::server {

class CaseWorkers {
 public:
  CaseWorkers(db::Store& store, EventHub& hub, Metrics& metrics, int count);
  ~CaseWorkers();

  void start();
  // A case was queued: wake an idle worker now rather than at its next poll.
  void wake();
  // Stops the case if a worker runs it; the store flag covers a case being claimed.
  void cancel(std::int64_t id);
  // Running cases go back to queued; returns when every worker has ended.
  void stop();

  int busy() const { return busy_.load(); }
  int alive() const { return alive_.load(); }
  int count() const { return count_; }

 private:
  void loop();
  void run_one(const db::CaseRecord& record);

  db::Store& store_;
  EventHub& hub_;
  Metrics& metrics_;
  int count_;
  std::vector<std::thread> threads_;
  std::atomic<bool> stopping_{false};
  std::atomic<int> busy_{0};
  std::atomic<int> alive_{0};

  std::mutex mutex_;
  std::condition_variable work_;
  std::uint64_t wakes_ = 0;
  std::map<std::int64_t, std::shared_ptr<std::atomic<bool>>> cancel_flags_;
};

}  // namespace aeroel::server
