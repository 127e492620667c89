// The bounded read every calibration, marker and config file goes through (host/files/text_file): refusals name
// the file and the reason; ordinary files, quotes and comments included, pass untouched.
#include <gtest/gtest.h>

#include <string>

#include "dualeye/errors.hpp"
#include "host/files/text_file.hpp"
#include "support/expect_error.hpp"
#include "support/test_support.hpp"

namespace dualeye {
namespace {

using test::error_of;

class TextFile : public ::testing::Test {
 protected:
  std::string write(const std::string& text) {
    const std::string path = dir_ / "file.yml";
    test::write_text(path, text);
    return path;
  }
  std::string refusal(const std::string& text) {
    const std::string path = write(text);
    const std::string message = error_of<UsageError>([&] { read_text_file(path); });
    EXPECT_EQ(message.rfind(path + ": cannot open/parse: ", 0), 0u) << message;
    return message.substr(message.find("parse: ") + 7);
  }
  test::ScratchDir dir_{"io-text"};
};

TEST_F(TextFile, OrdinaryTextIsReturnedAsWritten) {
  const std::string text = "name: Bob's \"[{\" marker # [[[[\nlist: [[1, 2], {a: '[['}]\n";
  EXPECT_EQ(read_text_file(write(text)), text);
  EXPECT_EQ(read_text_file(write("")), "");
}

TEST_F(TextFile, MissingFileOrFolderIsNamed) {
  EXPECT_CONTAINS(error_of<UsageError>([&] { read_text_file(dir_ / "nope.yml"); }), "no such file or not readable");
  EXPECT_CONTAINS(error_of<UsageError>([&] { read_text_file(dir_.path().string()); }), "no such file or not readable");
}

TEST_F(TextFile, ControlCharactersAreRefusedWithTheirLine) {
  EXPECT_EQ(refusal(std::string("a: 1\nb: \0x\n", 10)), "control character 0x00 at line 2 (not a text file)");
  EXPECT_EQ(refusal("a: \x1b[1m\n"), "control character 0x1b at line 1 (not a text file)");
  EXPECT_NO_THROW(read_text_file(write("a:\t1\r\n")));
}

TEST_F(TextFile, DeepNestingIsRefusedBeforeAnyParser) {
  const std::string limit = std::to_string(kMaxTextNesting);
  EXPECT_EQ(refusal("x:\n" + std::string(100000, '[')), "nested deeper than " + limit + " levels at line 2");
  std::string braces;
  for (int i = 0; i < 100000; ++i) braces += "{\"a\":";
  EXPECT_EQ(refusal(braces), "nested deeper than " + limit + " levels at line 1");
  std::string tags;
  for (int i = 0; i < 100000; ++i) tags += "<a>";
  EXPECT_EQ(refusal(tags), "nested deeper than " + limit + " levels at line 1");
  const std::string at_limit = std::string(kMaxTextNesting, '[') + std::string(kMaxTextNesting, ']');
  EXPECT_NO_THROW(read_text_file(write(at_limit)));
}

TEST_F(TextFile, OversizedFileIsRefusedWithItsSize) {
  const std::string big(kMaxTextFileBytes + 1, ' ');
  EXPECT_EQ(refusal(big), std::to_string(big.size()) + " bytes, more than the 1 MiB such a file may hold");
}

}  // namespace
}  // namespace dualeye
