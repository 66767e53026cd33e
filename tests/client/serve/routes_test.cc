#include "client/serve/routes.h"

#include <gtest/gtest.h>

#include <tuple>

#include "client/output/html_escape.h"
#include "client/serve/html_escape.h"

namespace hopsweep::serve {
namespace {

TEST(RoutesTest, MatchesEveryRouteWithItsParts) {
  EXPECT_EQ(MatchRoute("GET", "/").route->kind, RouteKind::kSweepsPage);
  const RouteMatch sweep = MatchRoute("GET", "/sweeps/fig3-0a1b2c");
  ASSERT_TRUE(sweep.route);
  EXPECT_EQ(sweep.route->kind, RouteKind::kSweepPage);
  EXPECT_EQ(sweep.route->sweep_id, "fig3-0a1b2c");
  EXPECT_EQ(MatchRoute("GET", "/sweeps/x/query").route->kind, RouteKind::kQueryPage);
  EXPECT_EQ(MatchRoute("GET", "/api/sweeps").route->kind, RouteKind::kSweeps);
  EXPECT_EQ(MatchRoute("POST", "/api/sweeps").route->kind, RouteKind::kSubmit);
  EXPECT_EQ(MatchRoute("GET", "/api/sweeps/x/samples.csv").route->kind, RouteKind::kSamplesCsv);
  EXPECT_EQ(MatchRoute("POST", "/api/sweeps/x/cancel").route->kind, RouteKind::kCancel);
  const RouteMatch plot = MatchRoute("GET", "/api/sweeps/x/plots/optimum-2.svg");
  ASSERT_TRUE(plot.route);
  EXPECT_EQ(plot.route->kind, RouteKind::kPlot);
  EXPECT_EQ(plot.route->name, "optimum-2");
  EXPECT_EQ(MatchRoute("HEAD", "/api/sweeps/x/events").route->kind, RouteKind::kEvents);
  EXPECT_EQ(MatchRoute("GET", "/assets/dashboard.js").route->name, "dashboard.js");
  EXPECT_EQ(MatchRoute("GET", "/api/sweeps/x/cells").route->kind, RouteKind::kCells);
  EXPECT_EQ(MatchRoute("GET", "/api/sweeps/x/curves").route->kind, RouteKind::kCurves);
  EXPECT_EQ(MatchRoute("POST", "/api/sweeps/x/curves").error, RouteError::kMethodNotAllowed);
}

// The route `path` matches, with its id and name, as one comparable tuple (kind -1: none).
std::tuple<int, std::string, std::string> Parts(const char* path) {
  const RouteMatch m = MatchRoute("GET", path);
  if (!m.route) return {-1, "", ""};
  return {static_cast<int>(m.route->kind), m.route->sweep_id, m.route->name};
}

TEST(RoutesTest, MatchesTheDesignRoutes) {
  using Tuple = std::tuple<int, std::string, std::string>;
  EXPECT_EQ(Parts("/api/designs"), Tuple(static_cast<int>(RouteKind::kDesigns), "", ""));
  EXPECT_EQ(Parts("/designs/redesign-fig3-0a1b"), Tuple(static_cast<int>(RouteKind::kDesignPage), "redesign-fig3-0a1b", ""));
  EXPECT_EQ(Parts("/api/designs/d"), Tuple(static_cast<int>(RouteKind::kDesign), "d", ""));
  EXPECT_EQ(Parts("/api/designs/d/plots/pareto_stability.svg"),
            Tuple(static_cast<int>(RouteKind::kDesignPlot), "d", "pareto_stability"));
  EXPECT_EQ(MatchRoute("POST", "/api/designs/d").error, RouteError::kMethodNotAllowed);
}

TEST(RoutesTest, RefusesPathTraversalInEveryNamedSegment) {
  // Paths arrive percent-decoded, so "%2e%2e" is ".." here.
  for (const char* path : {"/assets/..", "/assets/.", "/assets/../CMakeLists.txt", "/assets/a/b.js",
                           "/assets//dashboard.js", "/assets/..%2fx", "/sweeps/../api", "/sweeps/..",
                           "/api/sweeps/../../etc/passwd", "/api/sweeps/x/plots/../../a.svg",
                           "/api/sweeps/x/plots/..svg", "/api/sweeps/x/plots/a%2fb.svg", "/api/sweeps/a b",
                           "/api/sweeps/x/plots/.svg", "/designs/..", "/designs/a/b", "/api/designs/..",
                           "/api/designs/d/plots/../x.svg", "/api/designs/d/plots/..svg", "/api/designs/d/x",
                           "assets/dashboard.js", ""}) {
    const RouteMatch m = MatchRoute("GET", path);
    EXPECT_FALSE(m.route) << path;
    EXPECT_EQ(m.error, RouteError::kNotFound) << path;
  }
}

TEST(RoutesTest, WrongMethodIsMethodNotAllowedNamingTheRightOne) {
  const RouteMatch m = MatchRoute("DELETE", "/api/sweeps/x");
  EXPECT_FALSE(m.route);
  EXPECT_EQ(m.error, RouteError::kMethodNotAllowed);
  EXPECT_EQ(m.allowed, "GET");
  EXPECT_EQ(MatchRoute("GET", "/api/sweeps/x/cancel").allowed, "POST");
  EXPECT_EQ(MatchRoute("PUT", "/api/sweeps").allowed, "GET, POST");
}

TEST(RoutesTest, SafeNames) {
  EXPECT_TRUE(IsSafeName("paper-fig3-0a1b2c"));
  EXPECT_TRUE(IsSafeName("a.b_c"));
  EXPECT_FALSE(IsSafeName(".."));
  EXPECT_FALSE(IsSafeName("a/b"));
  EXPECT_FALSE(IsSafeName("a\\b"));
  EXPECT_FALSE(IsSafeName(std::string(129, 'a')));
  EXPECT_FALSE(IsSafeName(""));
}

TEST(HtmlEscapeTest, ScriptInUserTextBecomesText) {
  EXPECT_EQ(client::EscapeHtml("<script>alert('x')</script>"), "&lt;script&gt;alert(&#39;x&#39;)&lt;/script&gt;");
  EXPECT_EQ(client::EscapeHtml("a & \"b\""), "a &amp; &quot;b&quot;");
  EXPECT_EQ(client::EscapeHtml("plain ütf-8"), "plain ütf-8");
}

TEST(HtmlEscapeTest, UrlComponentsKeepOnlyUnreservedBytes) {
  EXPECT_EQ(EscapeUrlComponent("h > 0.6 and model = 'full'"), "h%20%3E%200.6%20and%20model%20%3D%20%27full%27");
  EXPECT_EQ(EscapeUrlComponent("a-b_c.d~"), "a-b_c.d~");
  EXPECT_EQ(EscapeUrlComponent("\"<&>"), "%22%3C%26%3E");
}

}  // namespace
}  // namespace hopsweep::serve
