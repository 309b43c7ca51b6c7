// Issue 30, item 1: a web page the user opens must not be able to write to the tokenless server
// on loopback, neither cross-site (its Origin) nor through DNS rebinding (its Host), while curl,
// scripts and the dashboard (same origin) keep working. Through the router the server uses.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <string>

#include "api/cross_site.hpp"
#include "api/job_routes.hpp"
#include "api/result_routes.hpp"
#include "tests/api/error_body.hpp"
#include "tests/api/service_fixture.hpp"

namespace repose::api {
namespace {

using nlohmann::json;

TEST(HostOf, DropsThePortAndBracketsAndLowerCases) {
  EXPECT_EQ(host_of("127.0.0.1:8080"), "127.0.0.1");
  EXPECT_EQ(host_of("LocalHost"), "localhost");
  EXPECT_EQ(host_of("[::1]:8080"), "::1");
  EXPECT_EQ(host_of("[::1]"), "::1");
  EXPECT_EQ(host_of("evil.example:8080"), "evil.example");
  EXPECT_EQ(host_of(""), "");
  EXPECT_EQ(host_of("127.0.0.1:80x"), "");      // not a port
  EXPECT_EQ(host_of("[::1]x"), "");             // junk after the bracket
  EXPECT_EQ(host_of("a b"), "");                // not a host name
  EXPECT_EQ(host_of("127.0.0.1@evil:80"), "");  // userinfo is not a Host
}

class CrossSite : public ServiceFixture {
 protected:
  void SetUp() override {
    ServiceFixture::SetUp();
    add_job_routes(router_, *context_);
    add_result_routes(router_, *context_);
    router_.set_allowed_hosts(loopback_host_names("127.0.0.1"));
  }
  Response send(const std::string& method, const std::string& target, const std::string& body,
                const std::string& host, const std::string& origin,
                const std::string& content_type = "application/json") {
    Request r;
    r.method = method;
    EXPECT_TRUE(parse_target(target, &r)) << target;
    r.body = body;
    r.host = host;
    r.origin = origin;
    r.content_type = content_type;
    return router_.dispatch(r);
  }
  std::int64_t total(const std::string& target) {
    return json::parse(send("GET", target, "", "127.0.0.1:8080", "").body)
        .at("total")
        .get<std::int64_t>();
  }
};

// The probe's attack: a text/plain form post of a CSV from another site moved a prediction.
TEST_F(CrossSite, ATextPlainImportFromAnotherSiteIsRefusedAndStoresNothing) {
  const std::string csv = "rpm,mu_s,mu_r,aor_deg\n10,0.5,0.2,80\n20,0.5,0.2,80\n";
  const Response r = send("POST", "/v1/results/import?preset=paper&source=x", csv, "127.0.0.1:8080",
                          "http://evil.example", "text/plain");
  EXPECT_EQ(r.status, 403) << r.body;
  EXPECT_EQ(error_of(r).at("code"), "cross_origin");
  EXPECT_EQ(error_of(r).at("field"), "Origin");
  EXPECT_EQ(total("/v1/results"), 0);
  // A sandboxed frame or a file: page sends the opaque origin "null".
  EXPECT_EQ(send("POST", "/v1/jobs", R"({"preset":"tiny"})", "127.0.0.1:8080", "null").status, 403);
  EXPECT_EQ(total("/v1/jobs"), 0);
}

// DNS rebinding: evil.example resolves to 127.0.0.1, so the page is same-origin to itself.
TEST_F(CrossSite, ARequestNamingAnotherHostIsRefusedEvenFromItsOwnOrigin) {
  const Response r = send("POST", "/v1/jobs", R"({"preset":"tiny"})", "evil.example:8080",
                          "http://evil.example:8080");
  EXPECT_EQ(r.status, 403) << r.body;
  EXPECT_EQ(error_of(r).at("code"), "host_not_allowed");
  EXPECT_EQ(error_of(r).at("field"), "Host");
  EXPECT_EQ(send("POST", "/v1/jobs", R"({"preset":"tiny"})", "evil.example", "").status, 403);
  EXPECT_EQ(send("POST", "/v1/jobs", R"({"preset":"tiny"})", "", "").status, 403);  // no Host
  EXPECT_EQ(send("DELETE", "/v1/jobs/1", "", "evil.example", "").status, 403);
  EXPECT_EQ(total("/v1/jobs"), 0);
}

TEST_F(CrossSite, CurlScriptsAndTheDashboardStillWrite) {
  // curl and scripts: no Origin, a loopback Host under any of its names.
  EXPECT_EQ(send("POST", "/v1/jobs", R"({"preset":"tiny","rpm":10})", "127.0.0.1:8080", "").status,
            202);
  EXPECT_EQ(send("POST", "/v1/jobs", R"({"preset":"tiny","rpm":11})", "localhost:8080", "").status,
            202);
  EXPECT_EQ(send("POST", "/v1/jobs", R"({"preset":"tiny","rpm":12})", "[::1]:8080", "").status,
            202);
  // The dashboard: served by this server, so its Origin is the Host it was loaded from.
  EXPECT_EQ(send("POST", "/v1/jobs", R"({"preset":"tiny","rpm":13})", "localhost:8080",
                 "http://localhost:8080")
                .status,
            202);
  EXPECT_EQ(total("/v1/jobs"), 4);
}

// Issue 30: a body is accepted only in a media type its route documents, so a form or text/plain
// post (which a page sends without a CORS preflight) is not read as JSON or CSV.
TEST_F(CrossSite, ABodyInAnUndocumentedMediaTypeIsRefusedNamingTheAcceptedOnes) {
  const std::string job = R"({"preset":"tiny","rpm":14})";
  const Response form = send("POST", "/v1/jobs", job, "127.0.0.1:8080", "",
                             "application/x-www-form-urlencoded");
  EXPECT_EQ(form.status, 415) << form.body;
  EXPECT_EQ(error_of(form).at("code"), "unsupported_media_type");
  EXPECT_EQ(error_of(form).at("field"), "Content-Type");
  EXPECT_NE(error_of(form).at("message").get<std::string>().find("application/json"),
            std::string::npos);
  EXPECT_EQ(total("/v1/jobs"), 0);
  const std::string csv = "rpm,mu_s,mu_r,aor_deg\n10,0.5,0.2,30\n20,0.5,0.2,31\n";
  EXPECT_EQ(send("POST", "/v1/results/import?preset=paper", csv, "127.0.0.1:8080", "",
                 "text/plain")
                .status,
            415);
  EXPECT_EQ(total("/v1/results"), 0);
  // The documented types, with parameters or in another case, and no Content-Type at all.
  EXPECT_EQ(send("POST", "/v1/jobs", job, "127.0.0.1:8080", "", "Application/JSON; charset=utf-8")
                .status,
            202);
  EXPECT_EQ(send("POST", "/v1/jobs", R"({"preset":"tiny","rpm":15})", "127.0.0.1:8080", "", "")
                .status,
            202);
  EXPECT_EQ(send("POST", "/v1/results/import?preset=paper", csv, "127.0.0.1:8080", "",
                 "text/csv")
                .status,
            200);
}

// Issue 30: a rebinding page reads what it fetches (it is same-origin to itself), so the Host
// check covers reads too.
TEST_F(CrossSite, AReadThroughDnsRebindingIsRefused) {
  const Response r = send("GET", "/v1/jobs", "", "evil.example:8080", "http://evil.example:8080");
  EXPECT_EQ(r.status, 403) << r.body;
  EXPECT_EQ(error_of(r).at("code"), "host_not_allowed");
  EXPECT_EQ(send("GET", "/v1/results", "", "evil.example", "").status, 403);
}

// A page on another site fetching http://127.0.0.1 names this server's Host; the browser hides
// the answer from it (the server never sends Access-Control-Allow-Origin), so the read itself is
// not refused.
TEST_F(CrossSite, ACrossSiteReadNamingThisHostIsAnsweredWithoutCors) {
  const Response r = send("GET", "/v1/jobs", "", "127.0.0.1:8080", "http://evil.example");
  EXPECT_EQ(r.status, 200) << r.body;
  EXPECT_EQ(send("GET", "/v1/jobs", "", "localhost:8080", "").status, 200);
}

}  // namespace
}  // namespace repose::api
