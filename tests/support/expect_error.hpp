// Checking what a failure says: the message of the exception an action throws, and a substring check that
// prints the whole text when it fails.
#pragma once

#include <gtest/gtest.h>

#include <string>

namespace dualeye::test {

// The message of the `Error` that `action` throws; a test failure when it throws nothing.
template <class Error, class Action>
std::string error_of(Action&& action) {
  try {
    action();
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an exception";
  return {};
}

}  // namespace dualeye::test

#define EXPECT_CONTAINS(text, part) EXPECT_NE((text).find(part), std::string::npos) << "in: " << (text)
