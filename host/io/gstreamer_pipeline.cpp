#include "host/io/gstreamer_pipeline.hpp"

#include <gst/gst.h>

namespace dualeye {

std::optional<std::string> gstreamer_pipeline_error(const std::string& description) {
  GError* error = nullptr;
  if (!gst_init_check(nullptr, nullptr, &error)) {
    std::string reason = error != nullptr ? error->message : "GStreamer cannot start";
    if (error != nullptr) g_error_free(error);
    return reason;
  }
  GstElement* pipeline =
      gst_parse_launch_full(description.c_str(), nullptr, GST_PARSE_FLAG_FATAL_ERRORS, &error);
  if (pipeline != nullptr) gst_object_unref(pipeline);
  if (error == nullptr) return std::nullopt;
  std::string reason = error->message;
  g_error_free(error);
  return reason;
}

}  // namespace dualeye
