// The event streams of aeroeld (issue 6, acceptance item 3) against a real daemon. Its own
// executable so that ctest runs it alone (RUN_SERIAL): the /healthz bound of 100 ms is
// about the daemon, and other tests loading the two cores would measure them instead.
#include <algorithm>
#include <atomic>

#include <gtest/gtest.h>

#include "tests/server/daemon.h"

namespace aeroel::testing {
namespace {

using std::chrono::milliseconds;
using std::chrono::steady_clock;

class StreamTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = make_temp_dir("aeroeld-stream"); }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path db() const { return dir_ / "var" / "aeroel.db"; }
  fs::path dir_;
};

// Item 3: every sample in order with no gap; a reconnect with Last-Event-ID gets exactly
// the missed samples; 20 streams at once all get the full stream; /healthz stays fast.
TEST_F(StreamTest, EventStreamsAreCompleteAndResumable) {
  Daemon d(db());
  auto c = d.client();
  const Reply posted = post(c, "/v1/cases", slow_case(2.0, 2, "stream"));
  ASSERT_EQ(posted.status, 202);
  const long id = posted.body["id"];
  const std::size_t expected_samples = 2000 / 2 + 1;

  std::atomic<bool> streaming{true};
  std::vector<double> health_ms;
  std::thread health([&] {
    auto h = d.client();
    while (streaming) {
      const auto start = steady_clock::now();
      const auto r = h.Get("/healthz");
      health_ms.push_back(
          std::chrono::duration<double, std::milli>(steady_clock::now() - start).count());
      EXPECT_TRUE(r && r->status == 200);
      std::this_thread::sleep_for(milliseconds(50));
    }
  });

  // 20 clients at once, each collecting the steps of its sample events.
  constexpr int kClients = 20;
  std::vector<std::vector<long>> steps(kClients);
  std::vector<bool> got_done(kClients, false);
  std::vector<Json> rows;  // what client 0 received
  std::vector<std::thread> clients;
  for (int i = 0; i < kClients; ++i) {
    clients.emplace_back([&, i] {
      stream_events(d, id, "", [&](const Event& e) {
        if (e.event == "sample") {
          // Client 0 checks every row whole against the stored series below; the others
          // check the id against the row's step without a full parse, so that 20 parsers
          // do not load the two cores that the /healthz bound is about.
          if (i == 0) rows.push_back(Json::parse(e.data));
          const std::string prefix = "{\"step\":" + e.id + ",";
          EXPECT_EQ(e.data.compare(0, prefix.size(), prefix), 0) << e.data.substr(0, 40);
          steps[i].push_back(std::stol(e.id));
        }
        if (e.event == "done") got_done[i] = true;
        return e.event != "done";
      });
    });
  }

  // One client hangs up after 100 samples and comes back with Last-Event-ID.
  std::vector<long> first_part, second_part;
  std::string last_id;
  stream_events(d, id, "", [&](const Event& e) {
    if (e.event != "sample") return true;
    first_part.push_back(Json::parse(e.data)["step"]);
    last_id = e.id;
    return first_part.size() < 100;
  });
  ASSERT_EQ(first_part.size(), 100u);
  // Let the run go on while this client is away, so that there is something to miss.
  std::this_thread::sleep_for(milliseconds(300));
  bool resumed_done = false;
  stream_events(d, id, last_id, [&](const Event& e) {
    if (e.event == "sample") second_part.push_back(Json::parse(e.data)["step"]);
    if (e.event == "done") resumed_done = true;
    return e.event != "done";
  });
  for (std::thread& t : clients) t.join();
  streaming = false;
  health.join();

  const Json series = get(c, "/v1/cases/" + std::to_string(id) + "/series").body;
  std::vector<long> stored;
  for (const Json& s : series["samples"]) stored.push_back(s["step"]);
  ASSERT_EQ(stored.size(), expected_samples);
  ASSERT_EQ(rows.size(), stored.size());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    ASSERT_EQ(rows[k], series["samples"][k]) << "sample " << k;  // the same numbers
  }
  for (int i = 0; i < kClients; ++i) {
    EXPECT_EQ(steps[i], stored) << "client " << i;
    EXPECT_TRUE(got_done[i]) << "client " << i;
  }
  std::vector<long> joined = first_part;
  joined.insert(joined.end(), second_part.begin(), second_part.end());
  EXPECT_TRUE(resumed_done);
  EXPECT_EQ(joined, stored);  // nothing missed, nothing twice
  EXPECT_EQ(second_part.front(), first_part.back() + 2);

  ASSERT_FALSE(health_ms.empty());
  const double worst = *std::max_element(health_ms.begin(), health_ms.end());
  std::vector<double> sorted = health_ms;
  std::sort(sorted.begin(), sorted.end());
  std::cout << "healthz during 21 streams: " << health_ms.size() << " requests, median "
            << sorted[sorted.size() / 2] << " ms, worst " << worst << " ms (request "
            << std::distance(health_ms.begin(), std::max_element(health_ms.begin(), health_ms.end()))
            << ")\n";
  EXPECT_LT(worst, 100.0);
}

}  // namespace
}  // namespace aeroel::testing
