// A GoogleTest fixture that routes ODE's error, debug and message output to test failures: any
// message ODE prints during a test fails it (as MuJoCo's test fixture fails on any warning).
#pragma once

#include <gtest/gtest.h>
#include <ode/ode.h>

#include <cstdarg>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "worker/ode_handles.hpp"

namespace snakebot::testing {

class OdeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ensure_ode_initialised();
    saved_error_ = dGetErrorHandler();
    saved_debug_ = dGetDebugHandler();
    saved_message_ = dGetMessageHandler();
    dSetErrorHandler(&OdeTest::on_fatal);
    dSetDebugHandler(&OdeTest::on_fatal);
    dSetMessageHandler(&OdeTest::on_message);
    // QuickStep draws on ODE's global generator: every test starts from the same state, so that
    // it does not depend on which tests ran before it in the process.
    dRandSetSeed(0);
  }
  void TearDown() override {
    dSetErrorHandler(saved_error_);
    dSetDebugHandler(saved_debug_);
    dSetMessageHandler(saved_message_);
  }

 private:
  static std::string text(int num, const char* msg, va_list ap) {
    char buf[512];
    std::vsnprintf(buf, sizeof buf, msg, ap);
    return "ODE message " + std::to_string(num) + ": " + buf;
  }
  // ODE exits after an error or debug message if the handler returns, so it must not return.
  static void on_fatal(int num, const char* msg, va_list ap) {
    const std::string t = text(num, msg, ap);
    ADD_FAILURE() << t;
    throw std::runtime_error(t);
  }
  static void on_message(int num, const char* msg, va_list ap) {
    ADD_FAILURE() << text(num, msg, ap);
  }

  dMessageFunction* saved_error_ = nullptr;
  dMessageFunction* saved_debug_ = nullptr;
  dMessageFunction* saved_message_ = nullptr;
};

}  // namespace snakebot::testing
