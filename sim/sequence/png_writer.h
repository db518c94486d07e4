// PNG files written through libpng directly, with the row filter chosen rather than searched.
//
// OpenCV's imwrite leaves libpng's adaptive filtering on, which tries all five row filters on
// every row: half of the time of writing a Kinect frame's four images. One fixed filter, "up"
// (each byte minus the byte above), measured on a rendered 640x480 frame of wave_kinect (zlib
// level 1, run-length strategy, one core): colour 17.0 -> 9.1 ms and 493 -> 534 kB, depth in mm
// 6.3 -> 3.3 ms and 97 -> 91 kB, part and person labels 2.0 -> 0.7 ms each at the same size.
#pragma once

#include <string>

#include <opencv2/core.hpp>

namespace posebench::sim {

struct PngWriteOptions {
  /// zlib level 0 (stored) .. 9 (smallest); 1 is fast and still about 2x smaller than raw.
  int compression_level = 1;

  bool IsValid(std::string* error) const;
};

/// Writes image (CV_8UC1 grey, CV_8UC3 BGR stored as RGB, or CV_16UC1 grey) to path as PNG,
/// readable by any PNG reader (cv::imread gives the same pixels back). Any other type, an
/// unwritable path or a libpng failure: false and a message naming the path; a partly written
/// file is removed.
bool WritePngFile(const std::string& path, const cv::Mat& image, const PngWriteOptions& options,
                  std::string* error);

}  // namespace posebench::sim
