// A temporary store plus the shared handler context, for route tests without sockets.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <memory>

#include "api/router.hpp"
#include "api/service_context.hpp"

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
    context_ = std::make_unique<ServiceContext>(
        ServiceContext{*store_, models_, metrics_, {}, "test-version"});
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
  std::unique_ptr<ServiceContext> context_;
  Router router_;
};

}  // namespace repose::api
