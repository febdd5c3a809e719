#include "server/dispatcher.h"

#include <chrono>
#include <iostream>

namespace aeroel::server {

namespace {

constexpr auto kPollInterval = std::chrono::seconds(1);

}  // namespace

Dispatcher::Dispatcher(db::Store& store, EventHub& hub, Executor& executor)
    : store_(store), hub_(hub), executor_(executor) {}

Dispatcher::~Dispatcher() { stop(); }

void Dispatcher::start() { thread_ = std::thread([this] { loop(); }); }

void Dispatcher::wake() {
  {
    std::lock_guard lock(mutex_);
    ++wakes_;
  }
  changed_.notify_all();
}

void Dispatcher::stop() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void Dispatcher::loop() {
  for (;;) {
    std::uint64_t seen;
    {
      std::lock_guard lock(mutex_);
      if (stopping_) return;
      seen = wakes_;
    }
    if (executor_.has_room()) {
      std::optional<db::CaseRecord> claimed;
      try {
        claimed = store_.claim_next(executor_.kind());
      } catch (const std::exception& e) {
        std::cerr << "aeroeld: cannot claim a case: " << e.what() << "\n";
      }
      if (claimed) {
        executor_.start(*claimed);
        hub_.publish();
        continue;
      }
    }
    std::unique_lock lock(mutex_);
    changed_.wait_for(lock, kPollInterval, [&] { return stopping_ || wakes_ != seen; });
  }
}

}  // namespace aeroel::server
