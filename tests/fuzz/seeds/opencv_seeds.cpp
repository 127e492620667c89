// Seeds only OpenCV writes exactly: a calibration in XML and JSON as FileStorage writes them, and a small PNG
// frame. `opencv_seeds CALIB.yml FRAME.png OUTDIR` (make_seeds.sh builds and runs it).
#include <cstdio>
#include <string>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: opencv_seeds CALIB.yml FRAME.png OUTDIR\n");
    return 2;
  }
  const std::string out = argv[3];
  cv::FileStorage in(argv[1], cv::FileStorage::READ);
  if (!in.isOpened()) return 1;
  for (const char* ext : {".xml", ".json"}) {
    cv::FileStorage file(out + "/calibration/opencv" + ext, cv::FileStorage::WRITE);
    for (const char* key : {"M1", "D1", "M2", "D2", "R", "T"}) {
      cv::Mat m;
      in[key] >> m;
      file << key << m;
    }
    file << "image_width" << static_cast<int>(in["image_width"]) << "image_height"
         << static_cast<int>(in["image_height"]);
  }
  // The frame at 1/8 scale (80x60), so the seed stays small; and the same in grey, which imread turns to BGR.
  cv::Mat frame = cv::imread(argv[2], cv::IMREAD_COLOR), small, grey;
  if (frame.empty()) return 1;
  cv::resize(frame, small, {frame.cols / 8, frame.rows / 8}, 0, 0, cv::INTER_AREA);
  cv::cvtColor(small, grey, cv::COLOR_BGR2GRAY);
  return cv::imwrite(out + "/frame_source/frame-bgr.png", small) && cv::imwrite(out + "/frame_source/frame-grey.png", grey) ? 0 : 1;
}
