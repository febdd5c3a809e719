#include "server/case_service.h"

#include <string>

namespace aeroel::server {

CaseService::CaseService(const ServiceConfig& config, db::Store& store, EventHub& hub,
                         Executor& executor, Dispatcher& dispatcher)
    : config_(config), store_(store), hub_(hub), executor_(executor), dispatcher_(dispatcher) {}

Submission CaseService::submit(const api::Case& c) {
  Submission result;
  const api::CaseWork size = c.work();
  if (size.steps > config_.max_steps) {
    result.errors.push_back({size.steps_path, size.steps_value,
                             "gives " + std::to_string(size.steps) + " time steps; this " +
                                 "service allows at most " + std::to_string(config_.max_steps)});
  }
  if (size.points > config_.max_points) {
    result.errors.push_back({size.points_path, nullptr,
                             "gives " + std::to_string(size.points) + " points; this " +
                                 "service allows at most " + std::to_string(config_.max_points)});
  }
  if (!result.errors.empty()) {
    result.outcome = Submission::Outcome::OverLimit;
    return result;
  }
  // Pending jobs of a scheduler count: they are queued, as the user sees them.
  if (store_.count_with_status(db::JobStatus::Queued) >= config_.max_queue) {
    result.outcome = Submission::Outcome::QueueFull;
    return result;
  }
  result.record = store_.insert_case({c.name(), std::string(c.kind()), c.filled().dump()});
  dispatcher_.wake();
  hub_.publish();
  return result;
}

Cancellation CaseService::cancel(std::int64_t id) {
  Cancellation result;
  std::optional<db::CaseRecord> r = store_.get_case(id);
  if (!r) return result;
  if (store_.cancel_queued(id)) {
    hub_.publish();
    result.outcome = Cancellation::Outcome::Cancelled;
  } else if (store_.request_cancel(id)) {
    executor_.cancel(id);
    result.outcome = Cancellation::Outcome::Requested;
  } else {
    // Finished already (or it just finished): cancelling again changes nothing.
    result.outcome = Cancellation::Outcome::Unchanged;
  }
  r = store_.get_case(id);
  if (!r) return {};
  result.record = *r;
  return result;
}

Purge CaseService::purge(std::int64_t id) {
  Purge result;
  const std::optional<db::CaseRecord> r = store_.get_case(id);
  if (!r) return result;
  if (!db::is_finished(r->status) || !store_.purge(id)) {
    result.outcome = Purge::Outcome::NotFinished;
    result.record = *r;
    return result;
  }
  hub_.publish();
  result.outcome = Purge::Outcome::Purged;
  return result;
}

}  // namespace aeroel::server
