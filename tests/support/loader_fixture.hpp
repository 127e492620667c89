// A fixture for the tests of one file loader: a scratch folder, a file written into it, and the UsageError the
// loader throws for it.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "dualeye/errors.hpp"
#include "support/expect_error.hpp"
#include "support/test_support.hpp"

namespace dualeye::test {

// Load: the loader under test, called with the file's path.
template <auto Load>
class LoaderTest : public ::testing::Test {
 protected:
  LoaderTest(const std::string& tag, std::string file_name) : dir_(tag), file_name_(std::move(file_name)) {}

  std::string write(const std::string& text) {
    const std::string path = dir_ / file_name_;
    write_text(path, text);
    return path;
  }
  // The message of the UsageError that loading `text` throws, less the "path: " that it must start with.
  std::string error(const std::string& text) {
    const std::string path = write(text);
    const std::string message = error_of<UsageError>([&] { Load(path); });
    EXPECT_EQ(message.rfind(path + ": ", 0), 0u) << "names the file first: " << message;
    return message.substr(std::min(message.size(), path.size() + 2));
  }

  ScratchDir dir_;

 private:
  std::string file_name_;
};

}  // namespace dualeye::test
