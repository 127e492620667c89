#include "host/hil/rtp_stream.hpp"

#include <cmath>

#include "dualeye/errors.hpp"

namespace dualeye::hil {
namespace {

// GStreamer's framerate is a fraction; a whole rate is written N/1 as the caps usually are.
std::string framerate(double fps) {
  const long whole = std::lround(fps);
  if (std::abs(fps - whole) < 1e-9) return std::to_string(whole) + "/1";
  return std::to_string(std::lround(fps * 1000)) + "/1000";
}

}  // namespace

std::string rtp_sender_pipeline(const std::string& host, int port, int width, int height, double fps) {
  return "appsrc ! video/x-raw,format=BGR,width=" + std::to_string(width) + ",height=" + std::to_string(height) +
         ",framerate=" + framerate(fps) + " ! rtpvrawpay mtu=60000 ! udpsink host=" + host +
         " port=" + std::to_string(port) + " sync=false";
}

std::string rtp_receiver_pipeline(int port, int width, int height) {
  return "udpsrc port=" + std::to_string(port) + " buffer-size=" + std::to_string(kReceiveBufferBytes) +
         " caps=\"application/x-rtp,media=video,clock-rate=90000,encoding-name=RAW,sampling=BGR,"
         "depth=(string)8,width=(string)" + std::to_string(width) + ",height=(string)" + std::to_string(height) +
         ",payload=96\" ! rtpvrawdepay ! videoconvert ! appsink sync=false max-buffers=1 drop=true";
}

RtpStream::RtpStream(const std::string& host, int port, int width, int height, double fps) {
  const std::string pipeline = rtp_sender_pipeline(host, port, width, height, fps);
  if (!writer_.open(pipeline, cv::CAP_GSTREAMER, 0, fps, cv::Size(width, height), true))
    throw InputError("hil: cannot open the GStreamer pipeline '" + pipeline + "'");
}

void RtpStream::write(const cv::Mat& image) { writer_.write(image); }

}  // namespace dualeye::hil
