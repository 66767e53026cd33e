#include "client/serve/dashboard.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "client/commands/sweep_commands.h"
#include "client/serve/db_progress.h"
#include "client/serve/sweep_views.h"
#include "core/model/sample_fields.h"
#include "core/spec/point_key.h"
#include "core/spec/sweep_spec.h"
#include "tests/scratch_dir.h"

// The dashboard end to end below the socket: a real results database written by ResultsStore,
// the real views (analysis and PLplot), real threads; requests go through Dispatch as the HTTP
// edge sends them.

namespace hopsweep::serve {
namespace {

using nlohmann::json;

// A spec whose name and description are markup: the page must show them as text.
constexpr const char* kSpec = R"(name = "<script>alert(1)</script>"
description = "a <b>bold</b> & \"quoted\" sweep"
model = "slip"
[robot]
m = [8.0, 10.0]
k = [8000.0, 10000.0]
h = 0.6
theta0 = { from = 10.0, to = 30.0, step = 2.0 }
)";
constexpr const char* kSweepId = "xss-000001";

class DashboardTest : public ::testing::Test {
 protected:
  // A finished sweep, every point stored; PartialSweepTest stores fewer.
  virtual protocol::SweepState State() const { return protocol::SweepState::kDone; }
  virtual std::uint64_t Stored(const spec::SweepSpec& spec) const { return spec.total_points; }

  void SetUp() override {
    db_ = dir_.path() + "/results.db";
    const spec::SweepSpec spec = spec::ParseSpec(kSpec, "test", {});
    {
      store::ResultsStore store(db_, store::ResultsStore::Access::kWrite);
      store::SweepRow row;
      row.id = kSweepId;
      row.name = spec.name;
      row.spec_text = kSpec;
      row.state = State();
      row.total = spec.total_points;
      row.job_size = 11;
      row.created_at = 1000;
      row.finished_at = 1100;
      store.CreateSweep(row);
      std::vector<store::RecordedSample> samples;
      for (std::uint64_t i = 0; i < Stored(spec); ++i) samples.push_back(Sample(spec, i));
      store.Record(kSweepId, {"w1", "host-a", "test"}, samples);
      store.AddDuplicates(kSweepId, 3);
      store.AddRefusedSamples(kSweepId, 11);  // a refused batch of one job
    }
    pool_ = std::make_unique<StorePool>(db_, 4);
    progress_ = std::make_unique<DatabaseProgress>(*pool_, board_, 0.05);
    const std::string db = db_;
    views_ = std::make_unique<ViewsCache>(*pool_, board_, [db](store::ResultsStore& s, const std::string& id, bool ended) {
      ViewInputs in;
      in.db_path = db;
      in.sweep_id = id;
      in.fit_surface = ended;
      return BuildSweepViews(s, in);
    }, limits_);
    context_.reset(new ServeContext{*pool_, *views_, board_, nullptr, limits_, {}, "127.0.0.1"});
  }

  // Point idx with e_hat a parabola in theta0 whose minimum moves with m: a known optimum per cell.
  static store::RecordedSample Sample(const spec::SweepSpec& spec, std::uint64_t idx) {
    const spec::Point point = spec::PointAt(spec, idx);
    store::RecordedSample s;
    s.idx = idx;
    s.params = point.params;
    s.gait = point.gait;
    s.values.assign(model::SampleFields().size(), 1.0);
    const double theta = point.gait.touchdown_angle_rad * 180.0 / 3.14159265358979323846;
    const double best = 16.0 + point.params.robot.mass_kg / 2;
    s.values[model::SampleFieldIndex("ehat")] = 5.0 + (theta - best) * (theta - best) / 50.0;
    s.wall_time_us = 10;
    return s;
  }

  HttpReply Get(const std::string& path, std::multimap<std::string, std::string> params = {}) {
    HttpRequest r;
    r.path = path;
    r.params = std::move(params);
    r.headers["host"] = "127.0.0.1:8080";
    return Dispatch(*context_, r);
  }

  std::string Streamed(const HttpReply& reply) {
    std::string body;
    reply.stream([&](std::string_view piece) {
      body += piece;
      return true;
    });
    return body;
  }

  // Waits (bounded) until `ready` holds; the views and counts are computed in the background.
  template <typename F>
  bool Eventually(F ready) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while (std::chrono::steady_clock::now() < deadline) {
      if (ready()) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return false;
  }

  bool ViewsReady() { return json::parse(Get("/api/sweeps/xss-000001").body)["views"]["status"] == "ready"; }

  hopsweep::testing::ScratchDir dir_;
  std::string db_;
  ServerLimits limits_;
  LiveBoard board_;
  std::unique_ptr<StorePool> pool_;
  std::unique_ptr<DatabaseProgress> progress_;
  std::unique_ptr<ViewsCache> views_;
  std::unique_ptr<ServeContext> context_;
};

TEST_F(DashboardTest, SweepsListHasTheIssuesFieldsWithCounts) {
  ASSERT_TRUE(Eventually([&] { return board_.Latest(kSweepId).has_value(); }));
  const HttpReply reply = Get("/api/sweeps");
  EXPECT_EQ(reply.status, 200);
  EXPECT_EQ(reply.content_type, "application/json");
  const json list = json::parse(reply.body);
  ASSERT_EQ(list.size(), 1u);
  EXPECT_EQ(list[0]["id"], kSweepId);
  EXPECT_EQ(list[0]["name"], "<script>alert(1)</script>");  // JSON carries the text as it is
  EXPECT_EQ(list[0]["state"], "done");
  EXPECT_EQ(list[0]["total"], 44);
  EXPECT_EQ(list[0]["done"], 44);
  EXPECT_EQ(list[0]["failed"], 0);
  EXPECT_EQ(list[0]["progress_source"], "database");
  // The cost of faults: samples computed more than once, stored duplicates + refused batches'.
  EXPECT_EQ(list[0]["duplicates"], 3);
  EXPECT_EQ(list[0]["refused_samples"], 11);
  EXPECT_EQ(list[0]["recomputed_samples"], 14);
  EXPECT_NE(Get("/").body.find("data-f=\"recomputed\">14<"), std::string::npos) << "the list page shows it";
}

TEST_F(DashboardTest, MarkupInSpecNameAndDescriptionIsShownAsText) {
  ASSERT_TRUE(Eventually([&] { return ViewsReady(); }));
  for (const std::string path : {"/", "/sweeps/xss-000001", "/sweeps/xss-000001/query"}) {
    const HttpReply page = Get(path);
    EXPECT_EQ(page.status, 200) << path;
    EXPECT_EQ(page.content_type, "text/html; charset=utf-8");
    EXPECT_NE(page.body.find("&lt;script&gt;alert(1)&lt;/script&gt;"), std::string::npos) << path;
    EXPECT_EQ(page.body.find("<script>alert"), std::string::npos) << path;
    EXPECT_EQ(page.body.find("<b>bold"), std::string::npos) << path;
    bool csp = false;
    for (const auto& [k, v] : page.headers) csp = csp || (k == "Content-Security-Policy" && v.find("script-src 'self'") != std::string::npos);
    EXPECT_TRUE(csp) << path;
  }
  EXPECT_NE(Get("/sweeps/xss-000001").body.find("a &lt;b&gt;bold&lt;/b&gt; &amp; &quot;quoted&quot; sweep"), std::string::npos);
}

TEST_F(DashboardTest, SweepPageRendersAPlaceholderBeforeTheViewsAndTablesAfter) {
  const std::string first = Get("/sweeps/xss-000001").body;  // the cache has nothing yet
  EXPECT_NE(first.find("computing…"), std::string::npos);
  ASSERT_TRUE(Eventually([&] { return ViewsReady(); }));
  const std::string page = Get("/sweeps/xss-000001").body;
  EXPECT_NE(page.find("<th data-col=\"theta0_opt_deg\">"), std::string::npos);
  EXPECT_NE(page.find("/api/sweeps/xss-000001/plots/optimum-1.svg"), std::string::npos);
}

TEST_F(DashboardTest, OptimaPageShapeSortAndBadSort) {
  ASSERT_TRUE(Eventually([&] { return ViewsReady(); }));
  const json page = json::parse(Get("/api/sweeps/xss-000001/optima",
                                    {{"sort", "theta0_opt_deg"}, {"order", "desc"}, {"limit", "3"}}).body);
  EXPECT_EQ(page["total_rows"], 4);
  EXPECT_EQ(page["rows"].size(), 3u);
  const auto col = std::find(page["columns"].begin(), page["columns"].end(), "theta0_opt_deg") - page["columns"].begin();
  // e_hat's minimum is at 16 + m/2 deg: 21 for m = 10, 20 for m = 8 (the parabola is exact there).
  EXPECT_NEAR(page["rows"][0][col].get<double>(), 21.0, 1e-9);
  EXPECT_GE(page["rows"][0][col].get<double>(), page["rows"][2][col].get<double>());
  const HttpReply bad = Get("/api/sweeps/xss-000001/optima", {{"sort", "nonsense"}});
  EXPECT_EQ(bad.status, 400);
  EXPECT_EQ(json::parse(bad.body)["error"], "sort = 'nonsense' is not a column of this table");
}

TEST_F(DashboardTest, PlotsAreSvgFromTheCacheAndUnknownOnesAre404) {
  ASSERT_TRUE(Eventually([&] { return ViewsReady(); }));
  const json plots = json::parse(Get("/api/sweeps/xss-000001/plots").body);
  int drawn = 0;
  for (const auto& p : plots["plots"]) drawn += !p["url"].is_null();
  EXPECT_GE(drawn, 3);
  const HttpReply svg = Get("/api/sweeps/xss-000001/plots/optimum-1.svg");
  EXPECT_EQ(svg.status, 200);
  EXPECT_EQ(svg.content_type, "image/svg+xml");
  EXPECT_NE(svg.body.find("<svg"), std::string::npos);
  EXPECT_EQ(Get("/api/sweeps/xss-000001/plots/nope-1.svg").status, 404);
}

TEST_F(DashboardTest, BadFilterIs400NamingTheProblem) {
  const HttpReply reply = Get("/api/sweeps/xss-000001/samples", {{"where", "ehat <"}});
  EXPECT_EQ(reply.status, 400);
  EXPECT_EQ(json::parse(reply.body)["error"], "bad filter at position 6: expected a number or a 'quoted string', found the end");
  const HttpReply column = Get("/api/sweeps/xss-000001/samples.csv", {{"where", "bogus > 1"}});
  EXPECT_EQ(column.status, 400);
  EXPECT_NE(json::parse(column.body)["error"].get<std::string>().find("unknown column 'bogus'"), std::string::npos);
  EXPECT_EQ(Get("/sweeps/xss-000001/query", {{"where", "ehat <"}}).status, 400);
}

// A filter under the length cap that SQLite's parser could not take used to answer 503 "the
// results database cannot be read", and the CSV route 200 with an empty body. A long flat chain
// now runs (the same rows as one comparison); one nested too deeply for SQLite is a 400 with the
// reason on both routes, before any CSV byte.
TEST_F(DashboardTest, LongFiltersRunAndTooComplexOnesAre400) {
  std::string chain = "k = 8000";
  for (int i = 0; i < 90; ++i) chain += " or ehat < 0";  // no sample has e_hat < 0: the same rows
  const HttpReply long_json = Get("/api/sweeps/xss-000001/samples", {{"where", chain}, {"limit", "1000"}});
  ASSERT_EQ(long_json.status, 200) << long_json.body;
  const HttpReply one = Get("/api/sweeps/xss-000001/samples", {{"where", "k = 8000"}, {"limit", "1000"}});
  EXPECT_EQ(json::parse(long_json.body)["rows"], json::parse(one.body)["rows"]);
  const HttpReply long_csv = Get("/api/sweeps/xss-000001/samples.csv", {{"where", chain}});
  ASSERT_EQ(long_csv.status, 200);
  ASSERT_TRUE(long_csv.stream);
  EXPECT_EQ(Streamed(long_csv), Streamed(Get("/api/sweeps/xss-000001/samples.csv", {{"where", "k = 8000"}})));

  std::string nested = "ehat < 1";
  for (int i = 0; i < 30; ++i) nested = "(k > 1 and (" + nested + ") or m < 2)";
  for (const char* route : {"/api/sweeps/xss-000001/samples", "/api/sweeps/xss-000001/samples.csv"}) {
    const HttpReply reply = Get(route, {{"where", nested}});
    EXPECT_EQ(reply.status, 400) << route;
    EXPECT_FALSE(reply.stream) << route;
    EXPECT_NE(json::parse(reply.body)["error"].get<std::string>().find("too deeply nested for the database"),
              std::string::npos) << route << ": " << reply.body;
  }
}

TEST_F(DashboardTest, SamplesPageAndKeysetPagination) {
  const json first = json::parse(Get("/api/sweeps/xss-000001/samples", {{"where", "m = 8"}, {"limit", "5"}}).body);
  EXPECT_EQ(first["rows"].size(), 5u);
  EXPECT_TRUE(first["more"].get<bool>());
  const std::uint64_t after = first["next_after"];
  const json second = json::parse(Get("/api/sweeps/xss-000001/samples",
                                      {{"where", "m = 8"}, {"limit", "100"}, {"after", std::to_string(after)}}).body);
  EXPECT_EQ(first["rows"].size() + second["rows"].size(), 22u);  // m = 8: 2 cells x 11 angles
  EXPECT_FALSE(second["more"].get<bool>());
  EXPECT_GT(second["rows"][0][0].get<std::uint64_t>(), after);
  const json offset = json::parse(Get("/api/sweeps/xss-000001/samples", {{"where", "m = 8"}, {"offset", "5"}, {"limit", "1"}}).body);
  EXPECT_EQ(offset["rows"][0], second["rows"][0]);
}

TEST_F(DashboardTest, CsvStreamIsExactlyTheQueryCommandsCsv) {
  const HttpReply reply = Get("/api/sweeps/xss-000001/samples.csv", {{"where", "k = 8000"}});
  ASSERT_TRUE(reply.stream);
  client::SweepCommand query;
  query.sweep_id = kSweepId;
  query.db = db_;
  query.where = "k = 8000";
  query.format = "csv";
  std::ostringstream expected;
  client::RunQuery(query, expected);
  EXPECT_EQ(Streamed(reply), expected.str());
  // A client that goes away stops the reading: one refused write, no more calls.
  int calls = 0;
  reply.stream([&](std::string_view) { return ++calls, false; });
  EXPECT_EQ(calls, 1);
}

TEST_F(DashboardTest, ErrorsAreJsonWithA4xxStatus) {
  const HttpReply unknown = Get("/api/sweeps/nope-1");
  EXPECT_EQ(unknown.status, 404);
  EXPECT_EQ(json::parse(unknown.body)["error"], "unknown sweep id nope-1");
  EXPECT_EQ(Get("/api/nothing").status, 404);
  EXPECT_EQ(Get("/assets/../CMakeLists.txt").status, 404);
  EXPECT_EQ(Get("/assets/nothing.js").status, 404);
  HttpRequest wrong;
  wrong.method = "DELETE";
  wrong.path = "/api/sweeps/xss-000001";
  wrong.headers["host"] = "localhost:8080";
  const HttpReply method = Dispatch(*context_, wrong);
  EXPECT_EQ(method.status, 405);
  EXPECT_EQ(json::parse(method.body)["status"], 405);
}

TEST_F(DashboardTest, AssetsAreEmbedded) {
  const HttpReply js = Get("/assets/dashboard.js");
  EXPECT_EQ(js.status, 200);
  EXPECT_EQ(js.content_type, "text/javascript; charset=utf-8");
  EXPECT_NE(js.body.find("EventSource"), std::string::npos);
  EXPECT_EQ(Get("/assets/hopsweep.css").content_type, "text/css; charset=utf-8");
}

TEST_F(DashboardTest, ForeignHostNamesAreRefusedOnALoopbackServer) {
  HttpRequest r;
  r.path = "/api/sweeps";
  r.headers["host"] = "attacker.example:8080";  // a page that rebound its own name to 127.0.0.1
  EXPECT_EQ(Dispatch(*context_, r).status, 403);
  r.headers["host"] = "localhost:8080";
  EXPECT_EQ(Dispatch(*context_, r).status, 200);
  EXPECT_TRUE(HostAllowed("attacker.example", "0.0.0.0"));  // bound elsewhere on purpose: any name
  EXPECT_TRUE(HostAllowed("[::1]:80", "::1"));
  EXPECT_FALSE(HostAllowed("", "127.0.0.1"));
}

TEST_F(DashboardTest, ControlNeedsAllowControlAndTheBearerToken) {
  HttpRequest cancel;
  cancel.method = "POST";
  cancel.path = "/api/sweeps/xss-000001/cancel";
  cancel.headers["host"] = "127.0.0.1:8080";
  EXPECT_EQ(Dispatch(*context_, cancel).status, 403);  // read-only by default
  context_->control = {true, "0123456789abcdef0123"};
  EXPECT_EQ(Dispatch(*context_, cancel).status, 401);
  cancel.headers["authorization"] = "Bearer 0123456789abcdef0124";
  EXPECT_EQ(Dispatch(*context_, cancel).status, 401);
  cancel.headers["authorization"] = "Bearer 0123456789abcdef0123";
  const HttpReply no_coordinator = Dispatch(*context_, cancel);  // authorised, but no DDS here
  EXPECT_EQ(no_coordinator.status, 503);
  HttpRequest submit = cancel;
  submit.path = "/api/sweeps";
  submit.body = "name = \"x\"\n[robot]\nh = -1\ntheta0 = 20.0\n";
  const HttpReply bad_spec = Dispatch(*context_, submit);
  EXPECT_EQ(bad_spec.status, 400);  // checked here before anything would be sent
  EXPECT_NE(json::parse(bad_spec.body)["error"].get<std::string>().find("robot.h"), std::string::npos) << bad_spec.body;
  EXPECT_FALSE(BearerMatches("Bearer ", ""));
}

TEST_F(DashboardTest, EventStreamSendsTheStateAndEndsOnceTheSweepIsDone) {
  ASSERT_TRUE(Eventually([&] { return board_.Latest(kSweepId).has_value(); }));
  const HttpReply reply = Get("/api/sweeps/xss-000001/events");
  EXPECT_EQ(reply.content_type, "text/event-stream");
  const std::string body = Streamed(reply);  // returns: the sweep is done
  EXPECT_EQ(body.rfind("retry: 2000\n\n", 0), 0u);
  const auto data = body.find("data: ");
  ASSERT_NE(data, std::string::npos);
  const json event = json::parse(body.substr(data + 6, body.find('\n', data) - data - 6));
  EXPECT_EQ(event["state"], "done");
  EXPECT_EQ(event["done"], 44);
  EXPECT_EQ(context_->live_clients.load(), 0);
}

TEST_F(DashboardTest, EventStreamsAreBounded) {
  context_->live_clients = limits_.max_live_clients;
  const HttpReply reply = Get("/api/sweeps/xss-000001/events");
  EXPECT_EQ(reply.status, 503);
  EXPECT_FALSE(reply.stream);
}

// A sweep still running: cells of 11 theta0 points each, the first two stored whole, the third
// 4 of its 11 (a job's batches arrive one by one), the fourth not at all.
class PartialSweepTest : public DashboardTest {
 protected:
  protocol::SweepState State() const override { return protocol::SweepState::kRunning; }
  std::uint64_t Stored(const spec::SweepSpec&) const override { return 26; }
};

// Issue 24 item 3: no blank cells (they were every cell of the errors table and its summaries,
// even of a finished sweep), an incomplete cell says how far it is, and the summaries are over
// the complete cells only, saying so.
TEST_F(PartialSweepTest, AnIncompleteCellSaysSoAndNoTableCellIsBlank) {
  ASSERT_TRUE(Eventually([&] { return ViewsReady(); }));
  const json errors = json::parse(Get("/api/sweeps/xss-000001/errors").body);
  ASSERT_EQ(errors["rows"].size(), 3u);
  const auto col = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(errors["columns"].begin(), errors["columns"].end(), name) - errors["columns"].begin());
  };
  std::size_t incomplete = 0;
  for (const json& row : errors["rows"]) {
    EXPECT_TRUE(row[col("m")].is_number()) << row;  // the cell's own columns are always there
    if (row[col("s_eq41")] == "4 of 11 points") {
      ++incomplete;
      EXPECT_EQ(row[col("theta0_opt_deg")], "4 of 11 points") << "no provisional optimum";
    } else {
      EXPECT_TRUE(row[col("s_eq41")].is_number()) << row;
      EXPECT_TRUE(row[col("theta0_opt_deg")].is_number()) << row;
    }
  }
  EXPECT_EQ(incomplete, 1u);
  ASSERT_EQ(errors["summaries"].size(), 1u);
  EXPECT_EQ(errors["summaries"][0]["title"], "summary of s (%) over the 2 complete cells of 3");
  ASSERT_EQ(errors["summaries"][0]["rows"].size(), 1u);
  for (const json& cell : errors["summaries"][0]["rows"][0]) EXPECT_FALSE(cell.is_null()) << errors["summaries"];
  EXPECT_EQ(errors["summaries"][0]["rows"][0][1], 2) << "cells";

  const std::string page = Get("/sweeps/xss-000001").body;
  EXPECT_NE(page.find("<td>4 of 11 points</td>"), std::string::npos);
  EXPECT_NE(page.find("<h3>summary of s (%) over the 2 complete cells of 3</h3>"), std::string::npos);
  EXPECT_EQ(page.find("<td></td>"), std::string::npos) << "a blank cell";
  // dropped_terms as text, not the JSON array ["..."] (none are dropped here).
  EXPECT_EQ(page.find("[]"), std::string::npos);
  EXPECT_NE(page.find("<td>dropped_terms</td><td>none</td>"), std::string::npos);
}

}  // namespace
}  // namespace hopsweep::serve
