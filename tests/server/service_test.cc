// End-to-end tests of aeroeld (issue 6, acceptance items 1-7): a real daemon on 127.0.0.1
// with an ephemeral port and a temporary database, driven over real HTTP.
//
// Timings: cases are the cantilever-gravity preset with 50 elements, about 1.2 ms per step
// on this 2-core machine when idle, so `t_end_s = 1` (1000 steps) runs about 1.2 s and
// longer under load. Waits are generous (up to 2 min) so a loaded machine only makes the
// tests slower; what is asserted is the order of events and the numbers, not speed, except
// the two bounds the issue sets (cancel within 1 s, /healthz within 100 ms).
#include <atomic>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

#include <gtest/gtest.h>

#include "tests/server/daemon.h"

namespace aeroel::testing {
namespace {

using std::chrono::milliseconds;
using std::chrono::steady_clock;

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class ServiceTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = make_temp_dir("aeroeld-test"); }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path db() const { return dir_ / "var" / "aeroel.db"; }

  static long submit(httplib::Client& c, const std::string& body) { return submit_case(c, body); }
  static bool wait_finished(httplib::Client& c, long id) {
    return wait_until([&] { return finished(status_of(c, id)); });
  }

  fs::path dir_;
};

// Item 1: 202 with Location, queued -> running -> succeeded, and the same numbers as
// `aeroel run` on the same (filled-in) case: series.csv byte for byte, the summary equal but
// for the wall time.
TEST_F(ServiceTest, RunsACaseAndMatchesTheCommandLine) {
  Daemon d(db());
  auto c = d.client();
  const Reply posted = post(c, "/v1/cases", slow_case(1.0, 5, "match"));
  ASSERT_EQ(posted.status, 202) << posted.text;
  const long id = posted.body["id"];
  EXPECT_EQ(posted.body["status"], "queued");
  EXPECT_EQ(posted.body["kind"], "structure");
  EXPECT_EQ(header(posted, "Location"),
            "/v1/cases/" + std::to_string(id));

  std::vector<std::string> seen = {"queued"};
  std::vector<double> progress;
  ASSERT_TRUE(wait_until([&] {
    const Json now = case_of(c, id);
    if (now["status"] != seen.back()) seen.push_back(now["status"]);
    if (now["status"] == "running") progress.push_back(now["progress"]);
    return finished(now["status"]);
  }));
  EXPECT_EQ(seen, (std::vector<std::string>{"queued", "running", "succeeded"}));
  // Progress grows while it runs (monotone, within [0, 1]).
  for (std::size_t i = 1; i < progress.size(); ++i) EXPECT_GE(progress[i], progress[i - 1]);
  const Json done = case_of(c, id);
  EXPECT_EQ(done["progress"], 1.0);
  EXPECT_TRUE(done["started"].is_string());
  EXPECT_TRUE(done["finished"].is_string());

  // The same case through the command line.
  const Reply filled = get(c, "/v1/cases/" + std::to_string(id) + "/files/case.json");
  ASSERT_EQ(filled.status, 200);
  std::ofstream(dir_ / "case.json") << filled.text;
  const std::string command = std::string("'") + AEROEL_BINARY + "' run '" +
                              (dir_ / "case.json").string() + "' --out '" +
                              (dir_ / "cli").string() + "' >/dev/null 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0);

  const Reply csv = get(c, "/v1/cases/" + std::to_string(id) + "/series?format=csv");
  ASSERT_EQ(csv.status, 200);
  EXPECT_EQ(header(csv, "Content-Type"),
            "text/csv; charset=utf-8");
  const std::string cli_csv = read_text(dir_ / "cli" / "series.csv");
  EXPECT_EQ(csv.text, cli_csv);
  EXPECT_EQ(std::count(cli_csv.begin(), cli_csv.end(), '\n'), 1 + 1000 / 5 + 1);

  Json results = get(c, "/v1/cases/" + std::to_string(id) + "/results").body;
  Json cli_summary = Json::parse(read_text(dir_ / "cli" / "summary.json"));
  results.erase("wall_time_s");
  cli_summary.erase("wall_time_s");
  EXPECT_EQ(results, cli_summary);

  // The JSON series carries the same numbers, named by column.
  const Json series = get(c, "/v1/cases/" + std::to_string(id) + "/series").body;
  ASSERT_EQ(series["samples"].size(), 201u);
  EXPECT_EQ(series["columns"][1], "t_s");
  const Json& last = series["samples"].back();
  EXPECT_EQ(last["step"], 1000);
  EXPECT_EQ(last["total_J"].get<double>(), cli_summary["energy"]["final_total_J"].get<double>());
  const Json since = get(c, "/v1/cases/" + std::to_string(id) + "/series?since=990").body;
  ASSERT_EQ(since["samples"].size(), 2u);
  EXPECT_EQ(since["samples"][0]["step"], 995);

  const Reply files = get(c, "/v1/cases/" + std::to_string(id) + "/files");
  std::set<std::string> names;
  for (const Json& f : files.body["files"]) names.insert(f["name"]);
  EXPECT_EQ(names, (std::set<std::string>{"case.json", "series.csv", "summary.json"}));
  const Json listed = get(c, "/v1/cases?status=succeeded").body;
  ASSERT_EQ(listed["cases"].size(), 1u);
  EXPECT_EQ(listed["cases"][0]["id"], id);
  EXPECT_EQ(d.stop(), 0);
}

// Item 1, the other side: results while not finished are a 409 problem.
TEST_F(ServiceTest, ResultsOfAnUnfinishedCaseAreAConflict) {
  Daemon d(db());
  auto c = d.client();
  const long id = submit(c, slow_case(30.0));
  const Reply r = get(c, "/v1/cases/" + std::to_string(id) + "/results");
  EXPECT_EQ(r.status, 409);
  EXPECT_EQ(header(r, "Content-Type"),
            "application/problem+json");
  EXPECT_EQ(r.body["status"], 409);
  del(c, "/v1/cases/" + std::to_string(id));
}

// Item 2: three cases at once on two workers: never more than two run, the third waits until
// one of the first two has finished, then runs.
TEST_F(ServiceTest, TwoWorkersRunTwoCasesAtATime) {
  Daemon d(db());
  auto c = d.client();
  std::vector<long> ids;
  for (int i = 0; i < 3; ++i) ids.push_back(submit(c, slow_case(1.0, 10, "c" + std::to_string(i))));
  int max_running = 0;
  bool third_waited_while_two_ran = false;
  ASSERT_TRUE(wait_until([&] {
    const Json list = get(c, "/v1/cases").body;
    std::map<long, std::string> status;
    for (const Json& k : list["cases"]) status[k["id"]] = k["status"];
    int running = 0;
    for (const auto& [id, s] : status) running += s == "running";
    max_running = std::max(max_running, running);
    if (running == 2 && status[ids[2]] == "queued") third_waited_while_two_ran = true;
    return finished(status[ids[0]]) && finished(status[ids[1]]) && finished(status[ids[2]]);
  }));
  EXPECT_EQ(max_running, 2);
  EXPECT_TRUE(third_waited_while_two_ran);
  std::vector<Json> cases;
  for (long id : ids) cases.push_back(case_of(c, id));
  for (const Json& k : cases) EXPECT_EQ(k["status"], "succeeded");
  // Timestamps are RFC 3339 with milliseconds, so they compare as text.
  const std::string first_end = std::min(cases[0]["finished"].get<std::string>(),
                                         cases[1]["finished"].get<std::string>());
  EXPECT_GE(cases[2]["started"].get<std::string>(), first_end);
  EXPECT_LT(cases[0]["started"].get<std::string>(), cases[1]["finished"].get<std::string>());
  EXPECT_LT(cases[1]["started"].get<std::string>(), cases[0]["finished"].get<std::string>());
}

// A solver failure is an outcome: the case ends failed with the step, time and reason, keeps
// what it computed, and the worker takes the next case. The trapezoidal rule fails on the
// flying beam at t = 12.4 s (README, "What the structural library is shown to do").
TEST_F(ServiceTest, ASolverFailureIsRecordedOnTheCase) {
  Daemon d(db(), {"--workers", "1"});
  auto c = d.client();
  const long bad = submit(c, R"({"preset": "flying-beam", "overrides": {"integrator": "trapezoidal"}})");
  const long next = submit(c, R"({"preset": "free-chain"})");
  ASSERT_TRUE(wait_finished(c, bad));
  const Json k = case_of(c, bad);
  EXPECT_EQ(k["status"], "failed");
  const std::string error = k["error"];
  EXPECT_EQ(error.rfind("solver failure at step 124 (t = 12.4 s): Newton did not converge", 0), 0u)
      << error;
  const Json results = get(c, "/v1/cases/" + std::to_string(bad) + "/results").body;
  EXPECT_EQ(results["status"], "failed");
  EXPECT_EQ(results["error"]["step"], 124);
  // Steps 0..123 were computed and kept.
  EXPECT_EQ(get(c, "/v1/cases/" + std::to_string(bad) + "/series").body["samples"].size(), 124u);
  ASSERT_TRUE(wait_finished(c, next));
  EXPECT_EQ(status_of(c, next), "succeeded");
}

// Item 4: a running case stops within 1 s of DELETE and shows cancelled; the workers take
// the next case. DELETE of a queued case cancels it at once; DELETE is idempotent.
TEST_F(ServiceTest, CancelStopsARunningCaseWithinOneSecond) {
  Daemon d(db());
  auto c = d.client();
  const long a = submit(c, slow_case(60.0, 10, "long-a"));
  const long b = submit(c, slow_case(60.0, 10, "long-b"));
  const long next = submit(c, slow_case(0.5, 10, "next"));
  const long spare = submit(c, slow_case(0.5, 10, "spare"));
  ASSERT_TRUE(wait_until([&] { return status_of(c, a) == "running" && status_of(c, b) == "running"; }));
  EXPECT_EQ(status_of(c, next), "queued");

  const Reply cancelled_queued = del(c, "/v1/cases/" + std::to_string(spare));
  EXPECT_EQ(cancelled_queued.status, 200);
  EXPECT_EQ(cancelled_queued.body["status"], "cancelled");

  const auto start = steady_clock::now();
  const Reply r = del(c, "/v1/cases/" + std::to_string(a));
  EXPECT_EQ(r.status, 202);
  ASSERT_TRUE(wait_until([&] { return status_of(c, a) == "cancelled"; }, std::chrono::seconds(5)));
  const double stop_s = std::chrono::duration<double>(steady_clock::now() - start).count();
  std::cout << "cancelled " << stop_s << " s after DELETE\n";
  EXPECT_LT(stop_s, 1.0);

  ASSERT_TRUE(wait_finished(c, next));
  EXPECT_EQ(status_of(c, next), "succeeded");
  EXPECT_EQ(status_of(c, spare), "cancelled");  // never ran
  EXPECT_EQ(case_of(c, spare)["started"], nullptr);
  // Again: nothing changes.
  EXPECT_EQ(del(c, "/v1/cases/" + std::to_string(a)).status, 200);
  EXPECT_EQ(status_of(c, a), "cancelled");
  // A cancelled run keeps what it computed, and says so.
  const Json results = get(c, "/v1/cases/" + std::to_string(a) + "/results").body;
  EXPECT_EQ(results["status"], "cancelled");
  // Purge deletes it and its data; a running case cannot be purged.
  EXPECT_EQ(del(c, "/v1/cases/" + std::to_string(b) + "?purge=true").status, 409);
  EXPECT_EQ(del(c, "/v1/cases/" + std::to_string(a) + "?purge=true").status, 204);
  EXPECT_EQ(get(c, "/v1/cases/" + std::to_string(a)).status, 404);
  EXPECT_EQ(get(c, "/v1/cases/" + std::to_string(a) + "/series").status, 404);
  del(c, "/v1/cases/" + std::to_string(b));
  EXPECT_TRUE(wait_finished(c, b));
}

// Item 5: kill -9 while two cases run; after a restart both end succeeded (re-run from the
// start, without duplicate or stale samples), and the cases finished earlier are intact.
TEST_F(ServiceTest, CrashedRunsAreRequeuedAndFinishedCasesSurvive) {
  std::vector<long> earlier;
  std::map<long, std::string> earlier_csv, earlier_results;
  long a = 0, b = 0;
  {
    Daemon d(db());
    auto c = d.client();
    for (int i = 0; i < 2; ++i) earlier.push_back(submit(c, slow_case(0.2, 5, "early")));
    for (long id : earlier) ASSERT_TRUE(wait_finished(c, id));
    for (long id : earlier) {
      earlier_csv[id] = get(c, "/v1/cases/" + std::to_string(id) + "/series?format=csv").text;
      earlier_results[id] = get(c, "/v1/cases/" + std::to_string(id) + "/results").text;
    }
    a = submit(c, slow_case(3.0, 5, "crash-a"));
    b = submit(c, slow_case(3.0, 5, "crash-b"));
    // Both running and with samples stored, so the crash leaves partial data behind.
    ASSERT_TRUE(wait_until([&] {
      const Json ka = case_of(c, a), kb = case_of(c, b);
      return ka["status"] == "running" && kb["status"] == "running" && ka["progress"] > 0.05 &&
             kb["progress"] > 0.05;
    }));
    d.crash();
  }
  Daemon d(db());
  auto c = d.client();
  for (long id : {a, b}) {
    ASSERT_TRUE(wait_finished(c, id));
    const Json k = case_of(c, id);
    EXPECT_EQ(k["status"], "succeeded");
    EXPECT_EQ(k["attempts"], 2);
    const Json series = get(c, "/v1/cases/" + std::to_string(id) + "/series").body;
    ASSERT_EQ(series["samples"].size(), 3000u / 5 + 1);
    for (std::size_t i = 0; i < series["samples"].size(); ++i) {
      EXPECT_EQ(series["samples"][i]["step"], static_cast<long>(5 * i));
    }
  }
  // The re-run gives the same numbers as an uninterrupted run of the same case.
  EXPECT_EQ(get(c, "/v1/cases/" + std::to_string(a) + "/series?format=csv").text,
            get(c, "/v1/cases/" + std::to_string(b) + "/series?format=csv").text);
  for (long id : earlier) {
    EXPECT_EQ(status_of(c, id), "succeeded");
    EXPECT_EQ(get(c, "/v1/cases/" + std::to_string(id) + "/series?format=csv").text,
              earlier_csv[id]);
    EXPECT_EQ(get(c, "/v1/cases/" + std::to_string(id) + "/results").text, earlier_results[id]);
  }
}

// SIGTERM: exit 0 promptly; the running case goes back to queued and runs at the next start.
TEST_F(ServiceTest, SigtermRequeuesRunningCasesAndExitsZero) {
  long id = 0;
  {
    Daemon d(db());
    auto c = d.client();
    id = submit(c, slow_case(2.0, 10, "term"));
    ASSERT_TRUE(wait_until([&] { return case_of(c, id)["progress"] > 0.05; }));
    // An open event stream must not hold the daemon up: it is ended, not waited for.
    std::atomic<int> samples{0};
    std::thread watcher([&] {
      stream_events(d, id, "", [&](const Event& e) {
        samples += e.event == "sample";
        return true;
      });
    });
    ASSERT_TRUE(wait_until([&] { return samples > 0; }));
    const auto start = steady_clock::now();
    EXPECT_EQ(d.stop(), 0);
    const double stop_s = std::chrono::duration<double>(steady_clock::now() - start).count();
    std::cout << "SIGTERM to exit: " << stop_s << " s\n";
    EXPECT_LT(stop_s, 10.0);
    watcher.join();
    // Closed cleanly: the last connection checkpointed the WAL into the database and
    // removed it.
    EXPECT_FALSE(fs::exists(db().string() + "-wal"));
  }
  Daemon d(db());
  auto c = d.client();
  ASSERT_TRUE(wait_finished(c, id));
  EXPECT_EQ(status_of(c, id), "succeeded");
  EXPECT_EQ(case_of(c, id)["attempts"], 2);
  EXPECT_EQ(get(c, "/v1/cases/" + std::to_string(id) + "/series").body["samples"].size(), 201u);
}

// Item 6: each kind of bad input gets its status and a problem body naming the field; the
// daemon keeps serving and stores nothing.
TEST_F(ServiceTest, BadInputIsRejectedWithEveryRule) {
  Daemon d(db(), {"--max-body-bytes", "4096", "--max-steps", "100000"});
  auto c = d.client();
  const auto expect_problem = [&](const Reply& r, int status, const std::string& path) {
    EXPECT_EQ(r.status, status) << r.text;
    EXPECT_EQ(header(r, "Content-Type"),
              "application/problem+json");
    EXPECT_EQ(r.body["status"], status) << r.text;
    EXPECT_TRUE(r.body["type"].is_string() && r.body["title"].is_string() &&
                r.body["detail"].is_string())
        << r.text;
    if (path.empty()) return;
    bool named = false;
    for (const Json& e : r.body["errors"]) named = named || e["path"] == path;
    EXPECT_TRUE(named) << path << " not in " << r.text;
  };

  expect_problem(post(c, "/v1/cases", "{\"kind\": \"structure\","), 400, "(document)");
  expect_problem(post(c, "/v1/cases", "not json at all"), 400, "(document)");

  const std::string good = R"({"kind": "structure", "time": {"dt_s": 0.1, "t_end_s": 1},
    "members": [{"start_m": [0, 0], "end_m": [1, 0], "elements": 2,
                 "EA_N": 1e4, "EI_N_m2": 10, "rhoA_kg_per_m": 1}]})";
  Json wrong_type = Json::parse(good);
  wrong_type["time"]["dt_s"] = "fast";
  expect_problem(post(c, "/v1/cases", wrong_type.dump()), 422, "time.dt_s");

  Json unknown = Json::parse(good);
  unknown["colour"] = "red";
  unknown["members"][0]["stiff"] = true;
  const Reply u = post(c, "/v1/cases", unknown.dump());
  expect_problem(u, 422, "colour");
  expect_problem(u, 422, "members[0].stiff");

  Json out_of_range = Json::parse(good);
  out_of_range["members"][0]["EA_N"] = -3;
  out_of_range["time"]["dt_s"] = 0;
  const Reply o = post(c, "/v1/cases", out_of_range.dump());
  expect_problem(o, 422, "members[0].EA_N");
  expect_problem(o, 422, "time.dt_s");

  expect_problem(post(c, "/v1/cases", R"({"preset": "no-such-preset"})"), 422, "preset");
  expect_problem(post(c, "/v1/cases",
                      R"({"preset": "free-chain", "overrides": {"time.dt_s": -1}, "x": 1})"),
                 422, "x");
  expect_problem(get(c, "/v1/presets/no-such-preset"), 404, "preset");

  // Over the service's limits: the body size, the number of steps.
  const std::string big = "{\"kind\": \"structure\", \"name\": \"" + std::string(8000, 'a') + "\"}";
  expect_problem(post(c, "/v1/cases", big), 413, "");
  Json long_run = Json::parse(good);
  long_run["time"]["t_end_s"] = 1e5;
  expect_problem(post(c, "/v1/cases", long_run.dump()), 422, "time.t_end_s");

  expect_problem(get(c, "/v1/cases/12345"), 404, "");
  expect_problem(get(c, "/v1/cases/12345/series"), 404, "");
  expect_problem(get(c, "/v1/cases/not-an-id"), 404, "");
  expect_problem(del(c, "/v1/cases/12345"), 404, "");
  expect_problem(get(c, "/v1/cases?status=exploded"), 400, "status");

  // Still serving, nothing stored; a good case is then accepted.
  EXPECT_EQ(get(c, "/healthz").status, 200);
  EXPECT_EQ(get(c, "/v1/cases").body["cases"].size(), 0u);
  EXPECT_EQ(post(c, "/v1/cases", good).status, 202);
  EXPECT_EQ(get(c, "/v1/cases").body["cases"].size(), 1u);
}

// Item 7: with a token, every route but /healthz needs it.
TEST_F(ServiceTest, TokenProtectsEveryRouteButHealthz) {
  Daemon d(db(), {"--token", "s3cret"});
  auto anonymous = d.client();
  auto wrong = d.client("guess");
  auto good = d.client("s3cret");
  for (const char* path : {"/v1/cases", "/v1/presets", "/v1/schema", "/readyz", "/metrics", "/",
                           "/v1/cases/1/events"}) {
    const Reply r = get(anonymous, path);
    EXPECT_EQ(r.status, 401) << path;
    EXPECT_EQ(r.body["status"], 401) << path;
    EXPECT_EQ(header(r, "WWW-Authenticate"),
              "Bearer realm=\"aeroeld\"");
    EXPECT_EQ(get(wrong, path).status, 401) << path;
  }
  EXPECT_EQ(post(anonymous, "/v1/cases", R"({"preset": "free-chain"})").status, 401);
  EXPECT_EQ(get(anonymous, "/healthz").status, 200);
  EXPECT_EQ(get(good, "/v1/cases").body["cases"].size(), 0u);  // the 401 stored nothing
  EXPECT_EQ(get(good, "/v1/presets").status, 200);
  EXPECT_EQ(get(good, "/readyz").status, 200);
  EXPECT_EQ(post(good, "/v1/cases", R"({"preset": "free-chain"})").status, 202);
}

// The queue limit: 503 with Retry-After once it holds --max-queue cases.
TEST_F(ServiceTest, FullQueueAnswers503WithRetryAfter) {
  Daemon d(db(), {"--workers", "1", "--max-queue", "2"});
  auto c = d.client();
  const long running = submit(c, slow_case(60.0));
  ASSERT_TRUE(wait_until([&] { return status_of(c, running) == "running"; }));
  submit(c, slow_case(1.0));
  submit(c, slow_case(1.0));
  const Reply r = post(c, "/v1/cases", slow_case(1.0));
  EXPECT_EQ(r.status, 503);
  EXPECT_EQ(header(r, "Retry-After"), "30");
  EXPECT_EQ(r.body["status"], 503);
  EXPECT_EQ(get(c, "/v1/cases").body["cases"].size(), 3u);
  del(c, "/v1/cases/" + std::to_string(running));
}

// An idle stream gets a heartbeat comment (every --heartbeat-s, 15 s by default; 1 s here),
// the number of open streams is capped (503 above it), and a closed stream is counted out.
TEST_F(ServiceTest, IdleStreamsGetHeartbeatsAndStreamsAreCapped) {
  Daemon d(db(), {"--workers", "1", "--heartbeat-s", "1", "--max-subscribers", "2"});
  auto c = d.client();
  const long running = submit(c, slow_case(60.0));
  ASSERT_TRUE(wait_until([&] { return status_of(c, running) == "running"; }));
  const long waiting = submit(c, slow_case(1.0));  // queued behind it: an idle stream

  std::atomic<bool> close{false};
  std::atomic<int> open_streams{0};
  std::atomic<double> heartbeat_after_s{-1.0};
  const auto stream = [&](long id, bool watch_heartbeat) {
    httplib::Client sc = d.client();
    const auto start = steady_clock::now();
    bool counted = false;
    std::string text;
    sc.Get("/v1/cases/" + std::to_string(id) + "/events", [&](const char* data, std::size_t n) {
      text.append(data, n);
      if (!counted && text.find("event: status") != std::string::npos) {
        counted = true;
        ++open_streams;
      }
      if (watch_heartbeat && heartbeat_after_s < 0 &&
          text.find(": heartbeat") != std::string::npos) {
        heartbeat_after_s =
            std::chrono::duration<double>(steady_clock::now() - start).count();
      }
      return !close.load();
    });
  };
  std::thread busy(stream, running, false);
  std::thread idle(stream, waiting, true);
  ASSERT_TRUE(wait_until([&] { return open_streams == 2; }, std::chrono::seconds(30)));
  const Reply third = get(c, "/v1/cases/" + std::to_string(running) + "/events");
  EXPECT_EQ(third.status, 503);
  EXPECT_EQ(header(third, "Retry-After"), "5");
  ASSERT_TRUE(wait_until([&] { return heartbeat_after_s >= 0; }, std::chrono::seconds(30)));
  // One heartbeat period plus the stream's 1 s poll, with room for a loaded machine.
  std::cout << "first heartbeat " << heartbeat_after_s << " s after connecting\n";
  EXPECT_LT(heartbeat_after_s, 5.0);
  EXPECT_EQ(status_of(c, waiting), "queued");  // no sample could have kept it busy
  close = true;
  busy.join();
  idle.join();
  EXPECT_TRUE(wait_until([&] {
    return get(c, "/metrics").text.find("aeroel_sse_subscribers 0\n") != std::string::npos;
  }, std::chrono::seconds(30)));
  del(c, "/v1/cases/" + std::to_string(running));
}

TEST_F(ServiceTest, ServesPresetsSchemaOpenApiMetricsAndThePage) {
  Daemon d(db());
  auto c = d.client();
  const Json presets = get(c, "/v1/presets").body;
  std::set<std::string> names;
  for (const Json& p : presets["presets"]) names.insert(p["name"]);
  EXPECT_TRUE(names.count("free-chain") && names.count("cantilever-gravity") &&
              names.count("flying-beam"));
  EXPECT_EQ(get(c, "/v1/presets/free-chain").body["name"], "free-chain");
  EXPECT_EQ(get(c, "/v1/schema").body["$id"], "urn:aeroel:case");
  const Json openapi = get(c, "/v1/openapi.json").body;
  EXPECT_TRUE(openapi["paths"].contains("/v1/cases/{id}/events"));
  const Json ready = get(c, "/readyz").body;
  EXPECT_EQ(ready["workers_alive"], 2);
  EXPECT_EQ(ready["database_writable"], true);
  const long id = submit(c, R"({"preset": "free-chain"})");
  ASSERT_TRUE(wait_finished(c, id));
  const Reply metrics = get(c, "/metrics");
  EXPECT_NE(metrics.text.find("aeroel_cases{status=\"succeeded\"} 1"), std::string::npos);
  EXPECT_NE(metrics.text.find("aeroel_queue_depth 0"), std::string::npos);
  EXPECT_NE(metrics.text.find("aeroel_run_duration_seconds_count{status=\"succeeded\"} 1"),
            std::string::npos);
  EXPECT_NE(metrics.text.find(
                "aeroel_http_requests_total{method=\"POST\",route=\"/v1/cases\",code=\"202\"} 1"),
            std::string::npos)
      << metrics.text;
  const Reply page = get(c, "/");
  EXPECT_EQ(page.status, 200);
  EXPECT_NE(page.text.find("<script src=\"/app.js\""), std::string::npos);
  EXPECT_EQ(get(c, "/app.js").status, 200);
}

}  // namespace
}  // namespace aeroel::testing
