// The rules of the service's cases, between the HTTP routes and the store: what a
// submission may be (the service's limits, a full queue), and the cancel and purge state
// machines. The routes (http_api.cc) only translate requests and outcomes.
//
//   cancel: queued (not yet with a scheduler) -> cancelled at once;
//           running, or pending with a scheduler -> marked, and the executor told: the case
//           ends cancelled when its run stops;
//           finished -> unchanged.
//   purge:  finished -> deleted with its samples and files; otherwise refused.
#pragma once

#include <cstdint>
#include <optional>

#include "api/case.h"
#include "db/store.h"
#include "server/dispatcher.h"
#include "server/executor.h"
#include "server/service_config.h"

namespace aeroel::server {

struct Submission {
  enum class Outcome { Accepted, OverLimit, QueueFull } outcome = Outcome::Accepted;
  db::CaseRecord record;  // Accepted: the stored case
  api::Errors errors;     // OverLimit: every limit the case exceeds
};

struct Cancellation {
  // Cancelled: it was queued and now is cancelled; Requested: the run is being stopped;
  // Unchanged: it had finished already.
  enum class Outcome { NotFound, Cancelled, Requested, Unchanged } outcome = Outcome::NotFound;
  db::CaseRecord record;
};

struct Purge {
  enum class Outcome { NotFound, NotFinished, Purged } outcome = Outcome::NotFound;
  db::CaseRecord record;  // NotFinished: the case as it is
};

class CaseService {
 public:
  CaseService(const ServiceConfig& config, db::Store& store, EventHub& hub, Executor& executor,
              Dispatcher& dispatcher);

  Submission submit(const api::Case& c);
  Cancellation cancel(std::int64_t id);
  Purge purge(std::int64_t id);

  const Executor& executor() const { return executor_; }

 private:
  const ServiceConfig& config_;
  db::Store& store_;
  EventHub& hub_;
  Executor& executor_;
  Dispatcher& dispatcher_;
};

}  // namespace aeroel::server
