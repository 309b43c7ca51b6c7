#include "api/router.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "api/error.hpp"
#include "api/etag.hpp"
#include "api/http_types.hpp"
#include "api/openapi.hpp"
#include "api/query.hpp"
#include "tests/api/error_body.hpp"

namespace repose::api {
namespace {

Request make(const std::string& method, const std::string& target, const std::string& body = {}) {
  Request r;
  r.method = method;
  EXPECT_TRUE(parse_target(target, &r));
  r.body = body;
  return r;
}

Router sample_router() {
  Router router;
  router.add({"GET",
              "/v1/things/{id}",
              [](const Request& r) {
                Response out;
                out.body = nlohmann::json{{"id", path_id(r)}}.dump();
                return out;
              },
              {"one thing", {}, "", {200, 404}}});
  router.add({"POST",
              "/v1/things",
              [](const Request& r) {
                auto body = parse_json_object(r.body);
                check_keys(body, {"size"});
                Response out;
                out.status = 202;
                out.body = nlohmann::json{{"size", json_double(body, "size", 0, 10)}}.dump();
                return out;
              },
              {"make a thing", {}, "application/json", {202}},
              true});
  router.add({"GET",
              "/v1/fail",
              [](const Request&) -> Response { throw std::runtime_error("boom"); },
              {"always fails", {}, "", {200}}});
  return router;
}

TEST(ParseTarget, DecodesPathAndQuery) {
  Request r;
  ASSERT_TRUE(parse_target("/v1/a%20b?x=1.5&name=hello+world&flag&y=%2F", &r));
  EXPECT_EQ(r.path, "/v1/a b");
  EXPECT_EQ(r.query.at("x"), "1.5");
  EXPECT_EQ(r.query.at("name"), "hello world");
  EXPECT_EQ(r.query.at("flag"), "");
  EXPECT_EQ(r.query.at("y"), "/");
}

// Issue 30, item 10: '+' in a path decoded as a space, so /v1/measurements/a+b named "a b".
TEST(ParseTarget, APlusIsASpaceInTheQueryOnly) {
  Request r;
  ASSERT_TRUE(parse_target("/v1/measurements/a+b?name=a+b&x=%2B", &r));
  EXPECT_EQ(r.path, "/v1/measurements/a+b");
  EXPECT_EQ(r.query.at("name"), "a b");
  EXPECT_EQ(r.query.at("x"), "+");
}

TEST(ParseTarget, RejectsMalformedEscapesAndAbsoluteForms) {
  Request r;
  EXPECT_FALSE(parse_target("/v1?x=%4", &r));
  EXPECT_FALSE(parse_target("/v1?x=%zz", &r));
  EXPECT_FALSE(parse_target("http://host/v1", &r));
}

TEST(Router, MatchesPathParameters) {
  Router router = sample_router();
  Request r = make("GET", "/v1/things/42");
  std::string pattern;
  Response out = router.dispatch(r, &pattern);
  EXPECT_EQ(out.status, 200);
  EXPECT_EQ(nlohmann::json::parse(out.body).at("id"), 42);
  EXPECT_EQ(pattern, "/v1/things/{id}");
}

TEST(Router, GetAnswersCarryAnETagAndRevalidateTo304) {
  Router router = sample_router();
  Request first = make("GET", "/v1/things/7");
  const Response a = router.dispatch(first);
  ASSERT_EQ(a.status, 200);
  ASSERT_FALSE(a.etag.empty());
  EXPECT_EQ(a.etag.front(), '"');
  EXPECT_EQ(a.cache_control, "no-cache");
  Request again = make("GET", "/v1/things/7");
  again.if_none_match = "\"other\", W/" + a.etag;
  const Response b = router.dispatch(again);
  EXPECT_EQ(b.status, 304);
  EXPECT_TRUE(b.body.empty());
  EXPECT_EQ(b.etag, a.etag);
  // Another body has another tag, so the held one no longer matches.
  Request other = make("GET", "/v1/things/8");
  other.if_none_match = a.etag;
  const Response c = router.dispatch(other);
  EXPECT_EQ(c.status, 200);
  EXPECT_NE(c.etag, a.etag);
  // Only a GET's 200 is tagged: not a POST, not an error.
  Request post = make("POST", "/v1/things", R"({"size":1})");
  EXPECT_TRUE(router.dispatch(post).etag.empty());
  Request missing = make("GET", "/v1/things/abc");
  missing.if_none_match = std::string(1, '*');  // (a literal trips GCC 12's -Wrestrict)
  const Response d = router.dispatch(missing);
  EXPECT_EQ(d.status, 404);
  EXPECT_TRUE(d.etag.empty());
}

TEST(ETag, MatchesListsWeakTagsAndTheWildcard) {
  EXPECT_TRUE(etag_matches("\"a\"", "\"a\""));
  EXPECT_TRUE(etag_matches(" \"x\" ,\"a\"", "\"a\""));
  EXPECT_TRUE(etag_matches("W/\"a\"", "\"a\""));
  EXPECT_TRUE(etag_matches("*", "\"a\""));
  EXPECT_FALSE(etag_matches("\"ab\"", "\"a\""));
  EXPECT_FALSE(etag_matches(",", "\"a\""));
  EXPECT_NE(body_etag("application/json", "{}"), body_etag("text/csv", "{}"));
  EXPECT_EQ(body_etag("application/json", "{}"), body_etag("application/json", "{}"));
}

TEST(Router, UnknownPathIs404AndWrongMethodIs405) {
  Router router = sample_router();
  Request missing = make("GET", "/v1/nothing");
  Response a = router.dispatch(missing);
  EXPECT_EQ(a.status, 404);
  EXPECT_EQ(error_of(a).at("code"), "not_found");
  Request wrong = make("DELETE", "/v1/things");
  Response b = router.dispatch(wrong);
  EXPECT_EQ(b.status, 405);
  Request bad_id = make("GET", "/v1/things/abc");
  Response c = router.dispatch(bad_id);
  EXPECT_EQ(c.status, 404);
  EXPECT_EQ(error_of(c).at("field"), "id");
}

TEST(Router, ErrorsCarryCodeMessageAndField) {
  Router router = sample_router();
  Request bad_json = make("POST", "/v1/things", "{not json");
  Response a = router.dispatch(bad_json);
  EXPECT_EQ(a.status, 400);
  EXPECT_EQ(error_of(a).at("code"), "bad_json");
  EXPECT_TRUE(error_of(a).at("field").is_null());

  Request unknown = make("POST", "/v1/things", R"({"size":1,"colour":"red"})");
  Response b = router.dispatch(unknown);
  EXPECT_EQ(b.status, 400);
  EXPECT_EQ(error_of(b).at("field"), "colour");

  Request range = make("POST", "/v1/things", R"({"size":11})");
  Response c = router.dispatch(range);
  EXPECT_EQ(c.status, 422);
  EXPECT_EQ(error_of(c).at("code"), "out_of_range");
  EXPECT_EQ(error_of(c).at("field"), "size");
  EXPECT_NE(error_of(c).at("message").get<std::string>().find("[0, 10]"), std::string::npos);

  Request ok = make("POST", "/v1/things", R"({"size":2.5})");
  EXPECT_EQ(router.dispatch(ok).status, 202);

  Request boom = make("GET", "/v1/fail");
  Response d = router.dispatch(boom);
  EXPECT_EQ(d.status, 500);
  EXPECT_EQ(error_of(d).at("code"), "internal");
  EXPECT_EQ(d.body.find("boom"), std::string::npos) << "internal details reach the client";
}

TEST(Router, TokenGuardsOnlyMutatingRoutes) {
  Router router = sample_router();
  router.set_token("s3cret");
  Request post = make("POST", "/v1/things", R"({"size":1})");
  Response denied = router.dispatch(post);
  EXPECT_EQ(denied.status, 401);
  EXPECT_EQ(error_of(denied).at("code"), "unauthorized");
  post.authorization = "Bearer wrong!";
  EXPECT_EQ(router.dispatch(post).status, 401);
  post.authorization = "Bearer s3cret";
  EXPECT_EQ(router.dispatch(post).status, 202);
  Request get = make("GET", "/v1/things/1");
  EXPECT_EQ(router.dispatch(get).status, 200);
}

TEST(Query, NamesTheFieldInEveryError) {
  Request r = make("GET", "/x?rpm=abc&mu_s=3&limit=5");
  try {
    query_double(r, "rpm", 0, 100);
    FAIL();
  } catch (const ApiError& e) {
    EXPECT_EQ(e.status(), 400);
    EXPECT_EQ(e.field(), "rpm");
  }
  try {
    query_double(r, "mu_s", 0, 2);
    FAIL();
  } catch (const ApiError& e) {
    EXPECT_EQ(e.status(), 422);
    EXPECT_EQ(e.field(), "mu_s");
  }
  try {
    query_double(r, "mu_r", 0, 2);
    FAIL();
  } catch (const ApiError& e) {
    EXPECT_EQ(e.status(), 400);
    EXPECT_EQ(e.field(), "mu_r");
  }
  EXPECT_EQ(query_int(r, "limit", 100, 1, 10), 5);
  EXPECT_EQ(query_int(r, "offset", 7, 0, 10), 7);
  EXPECT_THROW(check_query_names(r, {"rpm", "mu_s"}), ApiError);
}

TEST(OpenApi, ListsEveryRouteAndMethod) {
  Router router = sample_router();
  const auto doc = openapi_document(router, "9.9");
  EXPECT_EQ(doc.at("openapi"), "3.1.0");
  for (const auto& route : router.routes()) {
    std::string method = route.method;
    for (char& c : method) c = static_cast<char>(std::tolower(c));
    ASSERT_TRUE(doc.at("paths").contains(route.pattern)) << route.pattern;
    EXPECT_TRUE(doc.at("paths").at(route.pattern).contains(method)) << route.pattern;
  }
  EXPECT_TRUE(doc["paths"]["/v1/things"]["post"]["responses"].contains("401"));
  EXPECT_EQ(doc["paths"]["/v1/things/{id}"]["get"]["parameters"][0]["in"], "path");
  EXPECT_EQ(doc["paths"]["/v1/things"]["post"]["security"][0]["bearer"], nlohmann::json::array());
  EXPECT_TRUE(doc["paths"]["/v1/things/{id}"]["get"]["responses"].contains("404"));
  EXPECT_EQ(doc["components"]["schemas"]["Error"]["properties"]["error"]["required"],
            nlohmann::json::array({"code", "message"}));
}

}  // namespace
}  // namespace repose::api
