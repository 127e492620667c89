// One camera's frames out as a GStreamer RTP stream of raw BGR video over UDP (RFC 4175), and the receiver
// pipeline that reads it back into OpenCV (`dualeye servo --left/--right`, cv::VideoCapture with CAP_GSTREAMER).
// Raw video, not a codec: on loopback the bandwidth is free and the frames arrive bit-exact, without an
// encoder's latency.
#pragma once

#include <string>

#include <opencv2/videoio.hpp>

namespace dualeye::hil {

// appsrc ! video/x-raw,format=BGR,... ! rtpvrawpay mtu=60000 ! udpsink host=HOST port=PORT sync=false
std::string rtp_sender_pipeline(const std::string& host, int port, int width, int height, double fps);
// A frame arrives as one burst of datagrams (900 kB at 640 x 480): the socket must hold a few, or a receiver that
// is not scheduled in time loses the frame's lower part (the default 208 kB holds a quarter of one). The kernel
// caps it at net.core.rmem_max, which must be raised to this where it is lower.
inline constexpr int kReceiveBufferBytes = 4 << 20;

// udpsrc port=PORT buffer-size=4194304 caps="application/x-rtp,...,sampling=BGR,width=..,height=.." !
// rtpvrawdepay ! videoconvert ! appsink sync=false max-buffers=1 drop=true: only the newest frame is kept, as a
// live loop wants.
std::string rtp_receiver_pipeline(int port, int width, int height);

class RtpStream {
 public:
  // InputError "hil: cannot open the GStreamer pipeline '<pipeline>'" when OpenCV cannot start it.
  RtpStream(const std::string& host, int port, int width, int height, double fps);
  // `image`: 8-bit BGR of the size given.
  void write(const cv::Mat& image);

 private:
  cv::VideoWriter writer_;
};

}  // namespace dualeye::hil
