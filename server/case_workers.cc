#include "server/case_workers.h"

#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <iostream>

#include "api/case.h"
#include "api/json_text.h"
#include "server/runner.h"

namespace aeroel::server {

namespace {

constexpr auto kFlushInterval = std::chrono::milliseconds(100);
constexpr std::size_t kFlushRows = 256;
// An idle worker looks at the queue this often even if nobody wakes it (a case queued by
// another process on the same database, a missed wake).
constexpr auto kPollInterval = std::chrono::seconds(1);
constexpr int kWorkerNice = 10;

// The daemon's sink: series rows and progress to the store, batched.
class StoreSink : public RunSink {
 public:
  StoreSink(db::Store& store, EventHub& hub, std::int64_t id,
            std::function<bool()> keep_going)
      : store_(store), hub_(hub), id_(id), keep_going_(std::move(keep_going)) {}

  void begin(const api::Json& filled, const std::string& header) override {
    store_.set_series_header(id_, header);
    store_.put_file(id_, {"case.json", "application/json", api::pretty_json(filled)});
    last_flush_ = std::chrono::steady_clock::now();
  }
  void file(const std::string& name, const std::string& content_type,
            const std::string& content) override {
    store_.put_file(id_, {name, content_type, content});
  }
  void sample(long step, double t, const std::string& row) override {
    pending_.push_back({step, t, row});
    if (pending_.size() >= kFlushRows) flush();
  }
  bool progress(const Progress& p) override {
    if (p.total_steps > 0) {
      progress_ = static_cast<double>(p.step) / static_cast<double>(p.total_steps);
    }
    if (std::chrono::steady_clock::now() - last_flush_ >= kFlushInterval) flush();
    return keep_going_();
  }
  bool stop_requested() override { return !keep_going_(); }
  void flush() {
    store_.append_samples(id_, pending_, progress_);
    pending_.clear();
    last_flush_ = std::chrono::steady_clock::now();
    hub_.publish();
  }

 private:
  db::Store& store_;
  EventHub& hub_;
  std::int64_t id_;
  std::function<bool()> keep_going_;
  std::vector<db::SampleRow> pending_;
  double progress_ = 0.0;
  std::chrono::steady_clock::time_point last_flush_;
};

const char* status_name(RunStatus s) {
  switch (s) {
    case RunStatus::Succeeded:
      return "succeeded";
    case RunStatus::Failed:
      return "failed";
    case RunStatus::Cancelled:
      return "cancelled";
  }
  return "failed";
}

}  // namespace

CaseWorkers::CaseWorkers(db::Store& store, EventHub& hub, Metrics& metrics, int count)
    : store_(store), hub_(hub), metrics_(metrics), count_(count) {}

CaseWorkers::~CaseWorkers() { stop(); }

void CaseWorkers::start() {
  for (int i = 0; i < count_; ++i) threads_.emplace_back([this] { loop(); });
}

void CaseWorkers::wake() {
  {
    std::lock_guard lock(mutex_);
    ++wakes_;
  }
  work_.notify_all();
}

void CaseWorkers::cancel(std::int64_t id) {
  std::lock_guard lock(mutex_);
  const auto found = cancel_flags_.find(id);
  if (found != cancel_flags_.end()) found->second->store(true);
}

void CaseWorkers::stop() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
    for (auto& [id, flag] : cancel_flags_) flag->store(true);
  }
  work_.notify_all();
  for (std::thread& t : threads_) {
    if (t.joinable()) t.join();
  }
  threads_.clear();
}

void CaseWorkers::loop() {
  // Linux nices threads one by one: the solver yields the cores to the HTTP threads, so
  // the API and the streams stay responsive however long the runs are.
  setpriority(PRIO_PROCESS, static_cast<id_t>(gettid()), kWorkerNice);
  ++alive_;
  while (!stopping_) {
    std::optional<db::CaseRecord> job;
    std::uint64_t seen;
    {
      std::lock_guard lock(mutex_);
      seen = wakes_;
    }
    try {
      job = store_.claim_next();
    } catch (const std::exception& e) {
      std::cerr << "aeroeld: worker cannot claim a case: " << e.what() << "\n";
    }
    if (job) {
      hub_.publish();
      ++busy_;
      run_one(*job);
      --busy_;
      hub_.publish();
      continue;
    }
    std::unique_lock lock(mutex_);
    work_.wait_for(lock, kPollInterval, [&] { return stopping_ || wakes_ != seen; });
  }
  --alive_;
}

void CaseWorkers::run_one(const db::CaseRecord& record) {
  auto cancel_flag = std::make_shared<std::atomic<bool>>(false);
  {
    std::lock_guard lock(mutex_);
    cancel_flags_[record.id] = cancel_flag;
    if (stopping_) cancel_flag->store(true);
  }
  // A DELETE between the claim and the registration above set only the store's flag.
  if (record.cancel_requested || store_.cancel_requested(record.id)) cancel_flag->store(true);

  const auto start = std::chrono::steady_clock::now();
  // The metrics first, so that whoever sees the case finished also sees it counted.
  const auto finish = [&](const std::string& status, const std::optional<std::string>& summary,
                          const std::optional<std::string>& error) {
    metrics_.record_run(
        status, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    store_.finish_case(record.id, status, summary, error);
  };
  try {
    const api::Result<api::Case> c = api::parse_case_text(record.case_json);
    if (!c.ok()) {
      // The case was validated before it was stored; this is a bug or a foreign database.
      finish("failed", std::nullopt,
             "stored case no longer valid: " + api::to_string(c.errors().front()));
    } else {
      StoreSink sink(store_, hub_, record.id, [&] { return !cancel_flag->load(); });
      const RunOutcome outcome = run(c.value(), sink);
      sink.flush();
      if (outcome.status == RunStatus::Cancelled && stopping_ &&
          !store_.cancel_requested(record.id)) {
        // Shutdown, not a user's cancel: the case runs again at the next start.
        store_.requeue(record.id);
      } else {
        const std::string summary = api::pretty_json(outcome.summary);
        store_.put_file(record.id, {"summary.json", "application/json", summary});
        finish(status_name(outcome.status), summary,
               outcome.error.empty() ? std::nullopt : std::optional<std::string>(outcome.error));
      }
    }
  } catch (const std::exception& e) {
    try {
      finish("failed", std::nullopt, std::string("internal: ") + e.what());
    } catch (const std::exception& again) {
      std::cerr << "aeroeld: case " << record.id << " failed and cannot be recorded: "
                << again.what() << "\n";
    }
  }
  std::lock_guard lock(mutex_);
  cancel_flags_.erase(record.id);
}

}  // namespace aeroel::server
