// For the tests of refusals: the error a call must throw, and a text fixture with one edit.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "common/error.hpp"

namespace tl::test {

// The `Error` that `call` throws; a test failure naming `what` when it throws none.
template <class Error = tl::InputError, class Call>
Error error_of(Call&& call, const std::string& what) {
  try {
    call();
  } catch (const Error& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << what;
  return Error("none");
}

// `text` with the first `from` replaced by `to`; a test failure when `from` is not there.
inline std::string replace_once(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at == std::string::npos) return text;
  return text.replace(at, from.size(), to);
}

}  // namespace tl::test
