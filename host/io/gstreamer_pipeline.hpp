// A GStreamer pipeline description checked by GStreamer's own parser before OpenCV opens it.
//
// OpenCV 4.6 (Debian 12) hands a description with an unknown element or a broken link to GStreamer, which
// builds what it can and starts it; the sources it did build run on their own streaming threads, and those post
// a GLib critical to stderr after OpenCV has freed the pipeline (seen about half the time on a fresh plug-in
// registry). Parsing with fatal errors builds nothing when the description is wrong, so no thread starts, and
// the error says which element or link is at fault.
#pragma once

#include <optional>
#include <string>

namespace dualeye {

// GStreamer's reason the description cannot be built (for example `no element "no_such_element"`), or nothing
// when it parses. The check builds the pipeline in the NULL state and frees it: no element starts.
std::optional<std::string> gstreamer_pipeline_error(const std::string& description);

}  // namespace dualeye
