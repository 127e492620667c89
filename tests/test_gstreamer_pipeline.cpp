// GStreamer's parser as the judge of a pipeline description, before OpenCV opens it (host/io/gstreamer_pipeline).
#include "host/io/gstreamer_pipeline.hpp"

#include <gtest/gtest.h>

namespace dualeye {
namespace {

TEST(GStreamerPipeline, AWellFormedPipelinePasses) {
  EXPECT_EQ(gstreamer_pipeline_error("videotestsrc num-buffers=1 ! videoconvert ! appsink"), std::nullopt);
}

TEST(GStreamerPipeline, AnUnknownElementIsNamed) {
  const auto error = gstreamer_pipeline_error("videotestsrc ! no_such_element ! appsink");
  ASSERT_TRUE(error.has_value());
  EXPECT_NE(error->find("no_such_element"), std::string::npos) << *error;
}

TEST(GStreamerPipeline, ASyntaxErrorIsReported) {
  const auto error = gstreamer_pipeline_error("videotestsrc ! ! appsink");
  ASSERT_TRUE(error.has_value());
  EXPECT_NE(error->find("syntax"), std::string::npos) << *error;
}

TEST(GStreamerPipeline, AnUnknownPropertyIsReported) {
  const auto error = gstreamer_pipeline_error("videotestsrc no-such-property=3 ! appsink");
  ASSERT_TRUE(error.has_value());
  EXPECT_NE(error->find("no-such-property"), std::string::npos) << *error;
}

}  // namespace
}  // namespace dualeye
