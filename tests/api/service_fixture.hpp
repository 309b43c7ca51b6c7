// A temporary store plus the application the handlers share (service::App), for route tests
// without sockets.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <memory>

#include "api/metrics.hpp"
#include "api/router.hpp"
#include "service/app.hpp"

namespace repose::api {

class ServiceFixture : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           (std::string("repose_api_") +
            ::testing::UnitTest::GetInstance()->current_test_info()->name() + "_" +
            std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
    store_ = std::make_unique<storage::Store>((dir_ / "t.db").string());
    context_ = std::make_unique<service::App>(
        service::App{*store_, models_, {}, "test-version"});
  }
  void TearDown() override {
    context_.reset();
    store_.reset();
    std::filesystem::remove_all(dir_);
  }

  Response call(const std::string& method, const std::string& target, const std::string& body = {},
                const std::string& accept = {}) {
    Request r;
    r.method = method;
    EXPECT_TRUE(parse_target(target, &r)) << target;
    r.body = body;
    r.accept = accept;
    return router_.dispatch(r);
  }

  std::filesystem::path dir_;
  std::unique_ptr<storage::Store> store_;
  service::ModelRegistry models_;
  Metrics metrics_;
  std::unique_ptr<service::App> context_;
  Router router_;
};

}  // namespace repose::api
