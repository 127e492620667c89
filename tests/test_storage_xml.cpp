// OpenCV's XML storage read by our own parser (host/files/storage_xml): what cv::FileStorage writes reads back
// as the YAML tree the other forms give; malformed text is an XmlSyntaxError naming its line, never a crash.
#include <gtest/gtest.h>

#include <string>

#include <opencv2/core.hpp>

#include "host/files/storage_xml.hpp"

namespace dualeye {
namespace {

std::string error_line_and_text(const std::string& xml) {
  try {
    parse_storage_xml(xml);
  } catch (const XmlSyntaxError& e) {
    return std::to_string(e.line) + ": " + e.what();
  }
  ADD_FAILURE() << "accepted: " << xml;
  return {};
}

TEST(StorageXml, ReadsWhatOpenCvWrites) {
  cv::FileStorage out(".xml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
  const cv::Mat M = (cv::Mat_<double>(2, 3) << 1.5, 0, -2.25e-3, 4, 5e10, 6);
  out << "M" << M << "width" << 640 << "list" << std::vector<int>{7, 8, 9} << "name" << "two words";
  out << "nested" << "{" << "a" << 1 << "b" << "[" << 2 << 3 << "]" << "}";
  const YAML::Node root = parse_storage_xml(out.releaseAndGetString());

  ASSERT_TRUE(root.IsMap());
  EXPECT_EQ(root["M"]["rows"].as<int>(), 2);
  EXPECT_EQ(root["M"]["cols"].as<int>(), 3);
  EXPECT_EQ(root["M"]["dt"].as<std::string>(), "d");
  ASSERT_EQ(root["M"]["data"].size(), 6u);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(root["M"]["data"][i].as<double>(), M.at<double>(i / 3, i % 3)) << i;
  EXPECT_EQ(root["width"].as<int>(), 640);
  ASSERT_TRUE(root["list"].IsSequence());
  EXPECT_EQ(root["list"][2].as<int>(), 9);
  EXPECT_EQ(root["name"].as<std::string>(), "two words");
  EXPECT_EQ(root["nested"]["a"].as<int>(), 1);
  EXPECT_EQ(root["nested"]["b"][1].as<int>(), 3);
}

TEST(StorageXml, CommentsEntitiesAndEmptyElements) {
  const YAML::Node root = parse_storage_xml(
      "<?xml version=\"1.0\"?>\n<!-- made by hand -->\n<opencv_storage>\n<a>x &lt;&amp;&gt; y</a><!-- c -->\n"
      "<b/><c></c>\n</opencv_storage>\n");
  EXPECT_EQ(root["a"][1].as<std::string>(), "<&>");
  EXPECT_TRUE(root["b"].IsNull());
  EXPECT_TRUE(root["c"].IsNull());
  EXPECT_TRUE(parse_storage_xml("<opencv_storage></opencv_storage>").IsMap()) << "an empty storage has no keys";
}

TEST(StorageXml, MalformedTextNamesTheLine) {
  EXPECT_EQ(error_line_and_text("<?xml version=\"1.0\"\n<opencv_storage>"), "1: unterminated <?xml ...?> declaration");
  EXPECT_EQ(error_line_and_text("<opencv_storage>\n<M1>3</M2>\n</opencv_storage>"),
            "2: </...> does not close <M1>");
  EXPECT_EQ(error_line_and_text("<opencv_storage>\n<M1>3"), "2: <M1> is not closed");
  EXPECT_EQ(error_line_and_text("<root></root>"), "1: the root element is <root>, expected <opencv_storage>");
  EXPECT_EQ(error_line_and_text("<opencv_storage><a>1<b>2</b></a></opencv_storage>"), "1: <a> mixes text and elements");
  EXPECT_EQ(error_line_and_text("<opencv_storage><a>1</a><a>2</a></opencv_storage>"), "1: key <a> appears twice");
  EXPECT_EQ(error_line_and_text("<opencv_storage><a>&nbsp;</a></opencv_storage>"),
            "1: unknown entity (only &lt; &gt; &amp; &quot; &apos;)");
  EXPECT_EQ(error_line_and_text("<opencv_storage></opencv_storage>\n<more/>"), "2: text after </opencv_storage>");
  EXPECT_EQ(error_line_and_text("<opencv_storage><a x=1/></opencv_storage>"), "1: expected a quoted attribute value");
  EXPECT_EQ(error_line_and_text(""), "1: expected the <opencv_storage> element");
}

TEST(StorageXml, NestingIsBounded) {
  std::string deep = "<opencv_storage>";
  for (int i = 0; i < 100000; ++i) deep += "<a>";
  EXPECT_EQ(error_line_and_text(deep), "1: elements nested deeper than " + std::to_string(kMaxXmlDepth));
  std::string allowed = "<opencv_storage>";
  for (int i = 1; i < kMaxXmlDepth; ++i) allowed += "<a>";
  allowed += "1";
  for (int i = 1; i < kMaxXmlDepth; ++i) allowed += "</a>";
  EXPECT_TRUE(parse_storage_xml(allowed + "</opencv_storage>").IsMap());
}

}  // namespace
}  // namespace dualeye
