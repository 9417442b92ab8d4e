#include "common/base/errors.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <new>
#include <stdexcept>
#include <system_error>

namespace snakebot {
namespace {

TEST(Excerpt, ShortTextIsKeptAndLongTextIsCutWithItsLength) {
  EXPECT_EQ(excerpt("gt"), "gt");
  EXPECT_EQ(excerpt(std::string(60, 'a')), std::string(60, 'a'));
  EXPECT_EQ(excerpt(std::string(61, 'a')), std::string(60, 'a') + "... (61 characters)");
  EXPECT_EQ(excerpt(std::string(20'000'000, 'x'), 10), "xxxxxxxxxx... (20000000 characters)");
}

TEST(Excerpt, ControlAndNonAsciiBytesBecomeQuestionMarks) {
  EXPECT_EQ(excerpt("a\nb\tc\x01\xc3\xa9"), "a?b?c???");
}

TEST(Located, NamesTheLineWhenThereIsOne) {
  EXPECT_EQ(located("f.toml", 3, "bad"), "f.toml:3: bad");
  EXPECT_EQ(located("f.toml", 0, "bad"), "f.toml: bad");
}

// The exit and message main() gives for `thrown`.
template <typename E>
ErrorExit exit_of(E thrown) {
  return error_exit(std::make_exception_ptr(std::move(thrown)));
}

TEST(ErrorExit, InputErrorIsBadInputAndRuntimeFailureIsFailure) {
  const ErrorExit input = exit_of(InputError("run.toml:3: bad key"));
  EXPECT_EQ(input.code, ExitCode::BadInput);
  EXPECT_EQ(input.message, "snakebot: error: run.toml:3: bad key");
  const ErrorExit failure = exit_of(RuntimeFailure("worker rank 2 died"));
  EXPECT_EQ(failure.code, ExitCode::Failure);
  EXPECT_EQ(failure.message, "snakebot: failure: worker rank 2 died");
  EXPECT_EQ(static_cast<int>(ExitCode::BadInput), 2);
  EXPECT_EQ(static_cast<int>(ExitCode::Failure), 1);
}

TEST(ErrorExit, AFailureOfTheSystemIsAFailure) {
  const ErrorExit fs_error = exit_of(std::filesystem::filesystem_error(
      "cannot create directory", "out", std::make_error_code(std::errc::permission_denied)));
  EXPECT_EQ(fs_error.code, ExitCode::Failure);
  EXPECT_THAT(fs_error.message, testing::StartsWith("snakebot: failure: "));
  EXPECT_EQ(exit_of(std::bad_alloc()).code, ExitCode::Failure);
}

TEST(ErrorExit, InternalErrorAndOtherExceptionsAreBugsToReport) {
  const ErrorExit internal = exit_of(InternalError("breeding: empty population"));
  EXPECT_EQ(internal.code, ExitCode::Internal);
  EXPECT_EQ(static_cast<int>(ExitCode::Internal), 3);
  EXPECT_THAT(internal.message,
              testing::StartsWith("snakebot: internal error: breeding: empty population\n"));
  EXPECT_THAT(internal.message, testing::HasSubstr("this is a bug in snakebot; please report it"));
  const ErrorExit other = exit_of(std::out_of_range("vector::at"));
  EXPECT_EQ(other.code, ExitCode::Internal);
  EXPECT_THAT(other.message, testing::StartsWith("snakebot: internal error: vector::at\n"));
  EXPECT_EQ(exit_of(42).code, ExitCode::Internal);
}

TEST(Errors, TheTypedErrorsShareOneBase) {
  EXPECT_THROW(throw InputError("x"), Error);
  EXPECT_THROW(throw RuntimeFailure("x"), Error);
  EXPECT_THROW(throw InternalError("x"), Error);
}

}  // namespace
}  // namespace snakebot
