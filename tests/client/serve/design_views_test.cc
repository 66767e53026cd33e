#include "client/serve/design_views.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "client/design/design_json.h"
#include "client/design/fleet_evaluator.h"
#include "client/output/html_table.h"
#include "client/serve/dashboard.h"
#include "client/serve/serve_context.h"
#include "coordinator/job_transport.h"
#include "coordinator/scheduler.h"
#include "core/design/design_spec.h"
#include "core/model/sample_fields.h"
#include "core/spec/sweep_spec.h"
#include "tests/scratch_dir.h"
#include "worker/job_runner.h"

// The dashboard's designs end to end below the socket: examples/redesign-fig3.toml designed into
// a temporary database as `hopsweep design SPEC --db` does it (each evaluation an adaptive sweep
// stored by the real Scheduler, computed by the real worker's RunJob, in this process), then
// read back through Dispatch as the HTTP edge sends requests.

namespace hopsweep::serve {
namespace {

using nlohmann::json;

class InboxTransport : public coordinator::JobTransport {
 public:
  void Assign(const protocol::Assignment& assignment) override { inbox.push_back(assignment); }
  std::vector<protocol::Assignment> inbox;
};

// One evaluation sweep submitted and computed to its end, synchronously: a one-worker fleet.
std::string RunSweep(coordinator::Scheduler& scheduler, InboxTransport& transport, const std::string& text,
                     double& now) {
  const coordinator::SubmitResult submitted = scheduler.Submit(text, "design_views_test", now);
  if (!submitted.ok) throw std::runtime_error(submitted.error);
  const protocol::WorkerInfo worker{"test-worker", "test-host", "test-build", 1};
  const spec::SweepSpec spec = spec::ParseSpec(text, "design_views_test", {});
  model::Workspace workspace;
  std::uint64_t received = 0;
  while (!scheduler.IsFinished(submitted.sweep_id)) {
    now += 0.001;
    scheduler.OnWorkRequest({worker, 1, received, {}, {}, {}}, now);
    scheduler.Tick(now);
    std::vector<protocol::Assignment> jobs;
    jobs.swap(transport.inbox);
    if (jobs.empty()) throw std::runtime_error("the scheduler assigned nothing before the sweep finished");
    for (const protocol::Assignment& a : jobs) {
      ++received;
      worker::RunJob(spec, a.begin, a.end, a.offsets, workspace,
                     [&](protocol::SampleColumns&& samples, std::vector<protocol::SearchOutcome>&& optima, bool last) {
                       const protocol::ResultBatch batch{{a.worker_id, worker.host, worker.build_version, 0},
                                                         HOPSWEEP_MODEL_VERSION, a.sweep_id, a.job, a.attempt, a.begin,
                                                         last, protocol::Pack(samples), std::move(optima)};
                       scheduler.OnResults(batch, now);
                     });
    }
  }
  return submitted.sweep_id;
}

class DesignViewsTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new testing::ScratchDir("design_views");
    db_ = dir_->path() + "/results.db";
    spec_ = new design::DesignSpec(design::LoadDesignFile(std::string(HOPSWEEP_SOURCE_DIR) + "/examples/redesign-fig3.toml"));
    id_ = design::DesignId(spec_->base.text);
    store::ResultsStore writer(db_, store::ResultsStore::Access::kWrite);
    writer.RecordDesign({id_, spec_->base.name, spec_->base.text, 0});
    // Wider bounds: a design whose evaluations are not all stored (as one interrupted).
    std::string wider = spec_->base.text;
    wider.replace(wider.find("to = 2000.0"), 11, "to = 4000.0");
    writer.RecordDesign({"unfinished-design", "unfinished", wider, 0});
    InboxTransport transport;
    coordinator::Scheduler scheduler(writer, transport, {});
    double now = 1.0;
    design::FleetEvaluator fleet(*spec_, db_, {[&](const std::string& text) { return RunSweep(scheduler, transport, text, now); }, {}});
    run_ = new design::DesignRun(design::SearchDesign(*spec_, std::ref(fleet)));
  }
  static void TearDownTestSuite() {
    delete run_;
    delete spec_;
    delete dir_;
  }

  void SetUp() override {
    pool_ = std::make_unique<StorePool>(db_, 2);
    views_ = std::make_unique<ViewsCache>(*pool_, board_, [](store::ResultsStore&, const std::string&, bool) {
      return SweepViews{};
    }, limits_);
    context_.reset(new ServeContext{*pool_, *views_, board_, nullptr, limits_, {}, "127.0.0.1"});
  }

  HttpReply Get(const std::string& path) {
    HttpRequest r;
    r.path = path;
    r.headers["host"] = "127.0.0.1:8080";
    return Dispatch(*context_, r);
  }

  const design::Evaluation& Best() const { return run_->evaluations.at(run_->best.value()); }

  static testing::ScratchDir* dir_;
  static std::string db_, id_;
  static design::DesignSpec* spec_;
  static design::DesignRun* run_;
  ServerLimits limits_;
  LiveBoard board_;
  std::unique_ptr<StorePool> pool_;
  std::unique_ptr<ViewsCache> views_;
  std::unique_ptr<ServeContext> context_;
};

testing::ScratchDir* DesignViewsTest::dir_ = nullptr;
std::string DesignViewsTest::db_, DesignViewsTest::id_;
design::DesignSpec* DesignViewsTest::spec_ = nullptr;
design::DesignRun* DesignViewsTest::run_ = nullptr;

TEST_F(DesignViewsTest, ListsEveryStoredDesignWithItsBestEhat) {
  ASSERT_TRUE(run_->best.has_value()) << "the example design has a feasible best design";
  const HttpReply reply = Get("/api/designs");
  ASSERT_EQ(reply.status, 200) << reply.body;
  const json list = json::parse(reply.body);
  ASSERT_EQ(list.size(), 2u);
  for (const json& d : list) {
    if (d["id"] == id_) {
      EXPECT_EQ(d["name"], "redesign-fig3");
      EXPECT_EQ(d["objective"], "ehat_opt");
      EXPECT_EQ(d["finished"], true);
      EXPECT_EQ(d["evaluations"], run_->evaluations.size());
      EXPECT_EQ(d["ehat"].get<double>(), Best().objective_J_per_m);
    } else {
      EXPECT_EQ(d["id"], "unfinished-design");
      EXPECT_EQ(d["finished"], false);
      EXPECT_TRUE(d["ehat"].is_null());
      EXPECT_TRUE(d["evaluations"].is_null());
    }
  }
}

TEST_F(DesignViewsTest, OneDesignIsTheDesignCommandsJson) {
  const HttpReply reply = Get("/api/designs/" + id_);
  ASSERT_EQ(reply.status, 200) << reply.body;
  // What `hopsweep design SPEC --db --json` printed after the run, and `design ID --db --json` since.
  EXPECT_EQ(json::parse(reply.body), design::DesignRunToJson(*spec_, *run_));
  EXPECT_EQ(reply.body, design::DesignRunToJson(*spec_, *run_).dump());
}

TEST_F(DesignViewsTest, PageShowsTheBestDesignAndItsThreeFigures) {
  const HttpReply reply = Get("/designs/" + id_);
  ASSERT_EQ(reply.status, 200) << reply.body;
  const std::string& page = reply.body;
  const std::string ge = "<td>ge</td><td>" + client::CellText(json(Best().x.at(0))) + "</td>";
  EXPECT_NE(page.find(ge), std::string::npos) << "no " << ge << " in the page";
  EXPECT_NE(page.find("<td>e_hat</td><td>" + client::CellText(json(Best().objective_J_per_m)) + "</td>"), std::string::npos);
  EXPECT_NE(page.find("<td>active constraints</td><td>motor_feasible</td>"), std::string::npos);
  for (const char* name : {"pareto", "pareto_stability", "convergence"}) {
    const std::string url = "/api/designs/" + id_ + "/plots/" + name + ".svg";
    EXPECT_NE(page.find("<img src=\"" + url + "\""), std::string::npos) << name;
    const HttpReply svg = Get(url);
    ASSERT_EQ(svg.status, 200) << url << ": " << svg.body;
    EXPECT_EQ(svg.content_type, "image/svg+xml");
    EXPECT_NE(svg.body.find("<svg"), std::string::npos) << url;
  }
  EXPECT_EQ(Get("/api/designs/" + id_ + "/plots/curves.svg").status, 404);
}

TEST_F(DesignViewsTest, SweepsPageLinksTheDesigns) {
  const HttpReply reply = Get("/");
  ASSERT_EQ(reply.status, 200);
  EXPECT_NE(reply.body.find("<a href=\"/designs/" + id_ + "\">" + id_ + "</a>"), std::string::npos);
  EXPECT_NE(reply.body.find(client::CellText(json(Best().objective_J_per_m))), std::string::npos);
  EXPECT_NE(reply.body.find("not finished"), std::string::npos);  // the design without its evaluations
}

TEST_F(DesignViewsTest, UnknownDesignIs404AndAnUnfinishedOne409) {
  const HttpReply api = Get("/api/designs/no-such-design");
  EXPECT_EQ(api.status, 404);
  EXPECT_NE(json::parse(api.body)["error"].get<std::string>().find("unknown design id no-such-design"), std::string::npos);
  const HttpReply page = Get("/designs/no-such-design");
  EXPECT_EQ(page.status, 404);
  EXPECT_NE(page.body.find("No design no-such-design in this database."), std::string::npos);
  const HttpReply unfinished = Get("/api/designs/unfinished-design");
  EXPECT_EQ(unfinished.status, 409);
  EXPECT_NE(unfinished.body.find("is not finished"), std::string::npos);
  EXPECT_EQ(Get("/designs/..").status, 404);
}

}  // namespace
}  // namespace hopsweep::serve
