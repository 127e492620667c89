// docs/interface.md against the binary: every subcommand `dualeye --help` lists has its own heading there, and
// every option its `--help` lists is named in that section, so that a subcommand or an option added without its
// contract fails here.
#include <gtest/gtest.h>

#include <algorithm>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "support/test_support.hpp"

namespace dualeye {
namespace {

using test::run_dualeye;

// The first word of each line of a CLI11 help section ("Subcommands:", "Options:"), up to the next blank line.
std::vector<std::string> section_words(const std::string& help, const std::string& title) {
  std::vector<std::string> out;
  std::istringstream in(help);
  bool inside = false;
  for (std::string line; std::getline(in, line);) {
    if (line == title) {
      inside = true;
    } else if (inside && line.empty()) {
      inside = false;
    } else if (inside && line.starts_with("  ") && line[2] != ' ') {
      out.push_back(line.substr(2, line.find(' ', 2) - 2));
    }
  }
  return out;
}

// "-h,--help", "--calib": the long names of one option line's first word.
std::vector<std::string> long_names(const std::string& word) {
  std::vector<std::string> out;
  const std::regex name("--[A-Za-z0-9][A-Za-z0-9-]*");
  for (auto m = std::sregex_iterator(word.begin(), word.end(), name); m != std::sregex_iterator(); ++m)
    out.push_back(m->str());
  return out;
}

// The text under the heading that names `dualeye <sub>` in backticks, up to the next heading of its level or
// above; empty when there is no such heading.
std::string section_of(const std::string& page, const std::string& sub) {
  const std::regex heading("(^|\\n)(#{1,6}) [^\\n]*`dualeye " + sub + "`[^\\n]*");
  std::smatch m;
  if (!std::regex_search(page, m, heading)) return "";
  const std::size_t level = m[2].length();
  const std::size_t start = static_cast<std::size_t>(m.position(0) + m.length(0));
  std::size_t end = start;
  while ((end = page.find("\n#", end)) != std::string::npos) {
    const std::size_t hashes = page.find_first_not_of('#', end + 1) - (end + 1);
    if (hashes <= level && page[end + 1 + hashes] == ' ') break;
    ++end;
  }
  return page.substr(start, end == std::string::npos ? std::string::npos : end - start);
}

bool names_option(const std::string& text, const std::string& option) {
  return std::regex_search(text, std::regex("(^|[^A-Za-z0-9-])" + option + "($|[^A-Za-z0-9-])"));
}

TEST(InterfaceDoc, EverySubcommandOfTheBinaryHasItsSectionNamingEachOfItsOptions) {
  const std::string page = test::read_text((test::tests_dir().parent_path() / "docs" / "interface.md").string());
  ASSERT_FALSE(page.empty()) << "docs/interface.md is missing";
  const test::CommandResult help = run_dualeye("--help");
  ASSERT_EQ(help.exit_code, 0) << help.err;
  const std::vector<std::string> subs = section_words(help.out, "Subcommands:");
  // The ten the contract has named since 0.2.0: the parse of --help found the list.
  for (const char* known : {"track", "render", "compare", "dock", "servo", "scenarios", "bench", "fullsearch",
                            "gasweep", "hil"})
    EXPECT_NE(std::find(subs.begin(), subs.end(), known), subs.end()) << known << " not in dualeye --help";
  for (const std::string& sub : subs) {
    const std::string section = section_of(page, sub);
    if (section.empty()) {
      ADD_FAILURE() << "docs/interface.md has no heading for `dualeye " << sub << "`";
      continue;
    }
    const test::CommandResult sub_help = run_dualeye(sub + " --help");
    ASSERT_EQ(sub_help.exit_code, 0) << sub << ": " << sub_help.err;
    const std::vector<std::string> words = section_words(sub_help.out, "Options:");
    EXPECT_FALSE(words.empty()) << sub << " --help lists no options: " << sub_help.out;
    for (const std::string& word : words)
      for (const std::string& option : long_names(word)) {
        if (option == "--help") continue;
        EXPECT_TRUE(names_option(section, option))
            << "docs/interface.md's `dualeye " << sub << "` section does not name " << option;
      }
  }
}

// The section finder itself: it stops at the next heading of its level, not at a deeper one, and a subcommand
// whose name begins another's is not taken for it.
TEST(InterfaceDoc, ASectionRunsToTheNextHeadingOfItsLevel) {
  const std::string page =
      "## Commands\n### `dualeye dock`\ndock --runs\n#### Outputs\n--video\n### `dualeye docker`\n--other\n## End\n";
  const std::string dock = section_of(page, "dock");
  EXPECT_TRUE(names_option(dock, "--runs"));
  EXPECT_TRUE(names_option(dock, "--video"));
  EXPECT_FALSE(names_option(dock, "--other"));
  EXPECT_FALSE(names_option(dock, "--run"));  // a prefix of an option is not the option
  EXPECT_TRUE(names_option(section_of(page, "docker"), "--other"));
  EXPECT_EQ(section_of(page, "doc"), "");
}

// The binary's version is the newest one the CHANGELOG describes: a release bumped in CMakeLists.txt without its
// entry, or an entry without the bump, fails here.
TEST(Changelog, NewestEntryIsTheBinarysVersion) {
  const std::string log = test::read_text((test::tests_dir().parent_path() / "CHANGELOG.md").string());
  std::smatch newest;
  ASSERT_TRUE(std::regex_search(log, newest, std::regex("\\n## \\[([0-9]+\\.[0-9]+\\.[0-9]+)\\]")))
      << "CHANGELOG.md has no '## [x.y.z]' entry";
  const test::CommandResult version = run_dualeye("--version");
  ASSERT_EQ(version.exit_code, 0) << version.err;
  EXPECT_EQ(version.out, "dualeye " + newest[1].str() + "\n");
}

}  // namespace
}  // namespace dualeye
