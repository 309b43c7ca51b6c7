// The dashboard's files as the daemon serves them: every file named in the page is embedded and
// served with its media type, an ETag of its content and Cache-Control: no-cache, and answers 304
// when the browser holds the current copy; an unknown name is a 404 naming the field.
#include "api/web_assets.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <regex>
#include <set>

#include "api/system_routes.hpp"
#include "tests/api/service_fixture.hpp"

namespace repose::api {
namespace {

class WebAssets : public ServiceFixture {
 protected:
  void SetUp() override {
    ServiceFixture::SetUp();
    add_system_routes(router_, *context_, metrics_);
  }
};

TEST_F(WebAssets, ThePageAndEveryFileItLoadsAreServed) {
  const Response page = call("GET", "/");
  ASSERT_EQ(page.status, 200);
  EXPECT_EQ(page.content_type, "text/html; charset=utf-8");
  EXPECT_EQ(page.cache_control, "no-cache");
  EXPECT_EQ(page.etag, find_web_asset("index.html")->etag);
  // Every script and style sheet the page names, and every module app.js imports.
  std::set<std::string> names;
  const std::regex ref(R"re((?:src|href)="/assets/([^"]+)")re");
  for (auto it = std::sregex_iterator(page.body.begin(), page.body.end(), ref);
       it != std::sregex_iterator(); ++it)
    names.insert((*it)[1]);
  const std::regex import(R"re(from "\./([a-z_]+\.js)")re");
  for (const WebAsset& asset : web_assets()) {
    const std::string text(asset.body);
    for (auto it = std::sregex_iterator(text.begin(), text.end(), import);
         it != std::sregex_iterator(); ++it)
      names.insert((*it)[1]);
  }
  EXPECT_TRUE(names.count("plot.umd.min.js") && names.count("d3.min.js") && names.count("app.js") &&
              names.count("job_view.js"));
  for (const std::string& name : names) {
    const Response r = call("GET", "/assets/" + name);
    ASSERT_EQ(r.status, 200) << name;
    EXPECT_EQ(r.content_type,
              name.ends_with(".css") ? "text/css; charset=utf-8" : "text/javascript; charset=utf-8")
        << name;
    EXPECT_EQ(r.body, find_web_asset(name)->body) << name;
  }
}

TEST_F(WebAssets, TheBrowsersCurrentCopyIsA304) {
  const Response first = call("GET", "/assets/app.js");
  ASSERT_EQ(first.status, 200);
  Request again;
  again.method = "GET";
  ASSERT_TRUE(parse_target("/assets/app.js", &again));
  again.if_none_match = first.etag;
  const Response second = router_.dispatch(again);
  EXPECT_EQ(second.status, 304);
  EXPECT_TRUE(second.body.empty());
  // Files differ, so do their tags.
  EXPECT_NE(find_web_asset("app.js")->etag, find_web_asset("api.js")->etag);
}

TEST_F(WebAssets, AnUnknownFileIsA404) {
  const Response r = call("GET", "/assets/nope.js");
  EXPECT_EQ(r.status, 404);
  EXPECT_EQ(nlohmann::json::parse(r.body)["error"]["field"], "name");
  EXPECT_EQ(call("GET", "/assets/index.html").status, 404);  // the page is GET /
}

TEST(MediaType, FollowsTheExtension) {
  EXPECT_EQ(media_type_of("a.html"), "text/html; charset=utf-8");
  EXPECT_EQ(media_type_of("a.min.js"), "text/javascript; charset=utf-8");
  EXPECT_EQ(media_type_of("a.css"), "text/css; charset=utf-8");
  EXPECT_EQ(media_type_of("LICENSE"), "application/octet-stream");
}

}  // namespace
}  // namespace repose::api
