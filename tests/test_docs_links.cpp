// README.md, CHANGELOG.md and docs/ link only inside the repository (docs/interface.md is the contract, and a
// clone must carry everything its pages point to): every markdown link, image and HTML src/href, and every bare
// web address, is checked; a target must be a relative path that stays inside the repository and exists.
// Links inside code (fenced blocks, `spans`) are text, not links.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <regex>
#include <string>
#include <vector>

#include "support/test_support.hpp"

namespace dualeye {
namespace {

namespace fs = std::filesystem;
using test::ScratchDir;
using test::read_text;
using test::write_text;

// The page with its fenced blocks and code spans blanked (newlines kept, so a finding's line number is right).
std::string without_code(const std::string& page) {
  std::string out;
  bool fenced = false;
  std::size_t start = 0;
  while (start < page.size()) {
    std::size_t end = page.find('\n', start);
    if (end == std::string::npos) end = page.size();
    std::string line = page.substr(start, end - start);
    const auto text = line.find_first_not_of(' ');
    const bool fence =
        text != std::string::npos && (line.compare(text, 3, "```") == 0 || line.compare(text, 3, "~~~") == 0);
    if (fence || fenced) {
      if (fence) fenced = !fenced;
      line.clear();
    } else {
      line = std::regex_replace(line, std::regex("(`+)[^`].*?\\1|``"), " ");
    }
    out += line + '\n';
    start = end + 1;
  }
  return out;
}

int line_of(const std::string& text, std::size_t offset) {
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(offset), '\n'));
}

// Why `target`, linked from `page`, leaves the repository at `root` or points at nothing; "" when it is fine.
std::string problem(const fs::path& root, const fs::path& page, std::string target) {
  if (std::regex_search(target, std::regex("^[A-Za-z][A-Za-z0-9+.-]*:"))) return "a link outside the repository";
  if (target.starts_with("/") || target.starts_with("\\")) return "an absolute path";
  target = target.substr(0, target.find_first_of("#?"));
  if (target.empty()) return "";  // an anchor in the same page
  target = std::regex_replace(target, std::regex("%20"), " ");  // a space in a file name, as markdown writes it
  const fs::path resolved = (page.parent_path() / target).lexically_normal();
  const fs::path inside = resolved.lexically_relative(root);
  if (inside.empty() || *inside.begin() == "..") return "a path out of the repository";
  if (!fs::exists(resolved)) return "a file that does not exist";
  return "";
}

// One line per offending link of `page`: "docs/x.md:12: ../y.md: a path out of the repository".
std::vector<std::string> bad_links(const fs::path& root, const fs::path& page) {
  const std::string text = without_code(read_text(page.string()));
  const std::string name = page.lexically_relative(root).string();
  static const std::regex kinds[] = {
      std::regex(R"(\]\(\s*<?([^)\s>]+)>?(?:\s+["'(][^)]*)?\))"),  // [text](target), ![alt](target "title")
      std::regex(R"((?:^|\n)[ ]{0,3}\[[^\]\n]+\]:[ \t]*<?([^\s>]+))"),            // [label]: target
      std::regex(R"re(\b(?:src|href)\s*=\s*["']([^"']+)["'])re"),                  // <img src=...>, <a href=...>
      std::regex(R"(<((?:https?|ftp|file|mailto):[^>\s]+)>)"),                      // <https://...>
      std::regex(R"((?:^|[^(<"'\w/])((?:https?://|www\.)[^\s)>\]]+))"),            // a bare address GitHub links
  };
  std::vector<std::string> out;
  for (const std::regex& kind : kinds)
    for (auto m = std::sregex_iterator(text.begin(), text.end(), kind); m != std::sregex_iterator(); ++m) {
      std::string target = (*m)[1].str();
      if (target.starts_with("www.")) target = "http://" + target;
      const std::string why = problem(root, page, target);
      if (!why.empty())
        out.push_back(name + ":" + std::to_string(line_of(text, static_cast<std::size_t>(m->position(1)))) + ": " +
                      (*m)[1].str() + ": " + why);
    }
  return out;
}

// README.md, CHANGELOG.md and every markdown page under docs/.
std::vector<fs::path> pages(const fs::path& root) {
  std::vector<fs::path> out;
  for (const char* top : {"README.md", "CHANGELOG.md"})
    if (fs::exists(root / top)) out.push_back(root / top);
  for (const auto& entry : fs::recursive_directory_iterator(root / "docs"))
    if (entry.is_regular_file() && entry.path().extension() == ".md") out.push_back(entry.path());
  return out;
}

TEST(DocsLinks, ReadmeChangelogAndDocsLinkOnlyToFilesInsideTheRepository) {
  const fs::path root = fs::weakly_canonical(test::tests_dir().parent_path());
  ASSERT_TRUE(fs::exists(root / "README.md")) << root;
  ASSERT_TRUE(fs::exists(root / "docs" / "interface.md")) << "the contract's page is missing";
  const std::vector<fs::path> all = pages(root);
  EXPECT_GE(all.size(), 10u);  // the scan found the pages, not an empty folder
  std::vector<std::string> found;
  for (const fs::path& page : all)
    for (const std::string& bad : bad_links(root, page)) found.push_back(bad);
  std::string report;
  for (const std::string& bad : found) report += "\n  " + bad;
  EXPECT_TRUE(found.empty()) << found.size() << " link(s) leave the repository or point at nothing:" << report;
  // README's link to the contract is the one every user follows first.
  EXPECT_NE(read_text((root / "README.md").string()).find("](docs/interface.md)"), std::string::npos);
}

// The scanner itself, on a page of every kind of link: each bad one is found (with its line), each good one not.
TEST(DocsLinks, TheScanFindsEveryKindOfLinkThatLeavesTheRepository) {
  ScratchDir dir("docs-links");
  const fs::path root = fs::weakly_canonical(dir.path());
  fs::create_directories(root / "docs" / "img");
  write_text((root / "docs" / "img" / "figure one.png").string(), "png");
  write_text((root / "docs" / "other.md").string(), "# other\n");
  write_text((root / "README.md").string(), "# readme\n");
  const std::string page =
      "# page\n"
      "[ok](other.md) [ok](other.md#section) [ok](#here) ![ok](img/figure%20one.png) [ok](../README.md)\n"
      "[up](../../outside.md)\n"
      "[abs](/etc/passwd)\n"
      "[web](https://example.com/spec)\n"
      "![img](http://example.com/a.png \"title\")\n"
      "[file](file:///tmp/x.md)\n"
      "[gone](missing.md)\n"
      "[ref]: ../../spec/INTERFACE.md\n"
      "<img src=\"https://example.com/b.png\">\n"
      "<https://example.com/auto>\n"
      "see https://example.com/bare or www.example.com\n"
      "`[in code](../../no.md)` and a URL in code: `https://example.com`\n"
      "```\n[fenced](../../no.md) https://example.com\n```\n";
  write_text((root / "docs" / "page.md").string(), page);
  const std::vector<std::string> found = bad_links(root, root / "docs" / "page.md");
  const std::vector<std::string> expected = {
      "docs/page.md:3: ../../outside.md: a path out of the repository",
      "docs/page.md:4: /etc/passwd: an absolute path",
      "docs/page.md:5: https://example.com/spec: a link outside the repository",
      "docs/page.md:6: http://example.com/a.png: a link outside the repository",
      "docs/page.md:7: file:///tmp/x.md: a link outside the repository",
      "docs/page.md:8: missing.md: a file that does not exist",
      "docs/page.md:9: ../../spec/INTERFACE.md: a path out of the repository",
      "docs/page.md:10: https://example.com/b.png: a link outside the repository",
      "docs/page.md:11: https://example.com/auto: a link outside the repository",
      "docs/page.md:12: https://example.com/bare: a link outside the repository",
      "docs/page.md:12: www.example.com: a link outside the repository",
  };
  std::vector<std::string> sorted = found;
  std::sort(sorted.begin(), sorted.end(), [](const std::string& a, const std::string& b) {
    const auto line = [](const std::string& s) { return std::stoi(s.substr(s.find(':') + 1)); };
    return line(a) != line(b) ? line(a) < line(b) : a < b;
  });
  EXPECT_EQ(sorted, expected);
}

}  // namespace
}  // namespace dualeye
