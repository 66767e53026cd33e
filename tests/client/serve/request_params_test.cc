#include "client/serve/request_params.h"

#include <gtest/gtest.h>

#include "client/serve/server_limits.h"
#include "core/model/validation_error.h"

namespace hopsweep::serve {
namespace {

HttpRequest With(std::initializer_list<std::pair<std::string, std::string>> params) {
  HttpRequest r;
  for (const auto& [k, v] : params) r.params.emplace(k, v);
  return r;
}

// The ApiError's status and message of parsing `request`'s page.
std::pair<int, std::string> Refusal(const HttpRequest& request, const ServerLimits& limits = {}) {
  try {
    ParsePage(request, limits);
  } catch (const ApiError& e) {
    return {e.status(), e.what()};
  }
  return {0, ""};
}

TEST(RequestParamsTest, DefaultsAndGivenValues) {
  const ServerLimits limits;
  const PageRequest d = ParsePage(With({}), limits);
  EXPECT_EQ(d.limit, limits.default_page_rows);
  EXPECT_EQ(d.offset, 0u);
  EXPECT_FALSE(d.after);
  const PageRequest p = ParsePage(With({{"limit", "7"}, {"after", "41"}}), limits);
  EXPECT_EQ(p.limit, 7u);
  EXPECT_EQ(*p.after, 41u);
}

TEST(RequestParamsTest, BadValuesAre400NamingParameterValueAndRange) {
  ServerLimits limits;
  limits.max_page_rows = 1000;
  limits.max_offset = 100;
  auto [status, message] = Refusal(With({{"limit", "0"}}), limits);
  EXPECT_EQ(status, 400);
  EXPECT_EQ(message, "limit = 0 is not allowed: expected 1 to 1000");
  std::tie(status, message) = Refusal(With({{"limit", "1001"}}), limits);
  EXPECT_EQ(message, "limit = 1001 is not allowed: expected 1 to 1000");
  std::tie(status, message) = Refusal(With({{"limit", "ten"}}), limits);
  EXPECT_EQ(message, "limit = 'ten' is not allowed: expected an integer 1 to 1000");
  std::tie(status, message) = Refusal(With({{"offset", "-1"}}), limits);
  EXPECT_EQ(message, "offset = '-1' is not allowed: expected an integer 0 to 100");
  std::tie(status, message) = Refusal(With({{"offset", "101"}}), limits);
  EXPECT_EQ(message, "offset = 101 is not allowed: expected 0 to 100");
  std::tie(status, message) = Refusal(With({{"offset", "5"}, {"after", "3"}}), limits);
  EXPECT_EQ(message, "give offset or after, not both");
  std::tie(status, message) = Refusal(With({{"limit", "99999999999999999999999"}}), limits);
  EXPECT_EQ(status, 400);
}

TEST(RequestParamsTest, FilterLongerThanTheLimitIs400) {
  ServerLimits limits;
  limits.max_filter_chars = 10;
  EXPECT_EQ(FilterParam(With({{"where", "ehat < 6"}}), limits), "ehat < 6");
  try {
    FilterParam(With({{"where", "ehat < 6 and h > 1"}}), limits);
    FAIL() << "accepted a filter over the limit";
  } catch (const ApiError& e) {
    EXPECT_EQ(e.status(), 400);
    EXPECT_EQ(std::string(e.what()), "where is 18 characters long: at most 10 are allowed");
  }
}

TEST(ServerLimitsTest, ValidateNamesTheFieldOutOfRange) {
  ServerLimits limits;
  EXPECT_NO_THROW(Validate(limits));
  limits.max_live_clients = limits.threads;  // would leave no thread for pages
  try {
    Validate(limits);
    FAIL() << "accepted as many live clients as threads";
  } catch (const model::ValidationError& e) {
    EXPECT_EQ(std::string(e.what()),
              "--max-live-clients = 16 is not allowed: expected 1 to threads - 1 (each live client holds a thread)");
  }
  limits = {};
  limits.default_page_rows = limits.max_page_rows + 1;
  EXPECT_THROW(Validate(limits), model::ValidationError);
}

}  // namespace
}  // namespace hopsweep::serve
