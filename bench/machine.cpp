#include "bench/machine.h"

#include <sys/utsname.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <thread>

#include <Eigen/Core>
#include <opencv2/imgproc.hpp>

#include "bench/version.h"

namespace posebench::bench {

nlohmann::json MachineDescription() {
  std::string cpu = "unknown";
  std::ifstream info("/proc/cpuinfo");
  for (std::string line; std::getline(info, line);) {
    if (line.rfind("model name", 0) == 0) {
      cpu = line.substr(line.find(':') + 2);
      break;
    }
  }
  utsname u{};
  std::string kernel = "unknown";
  if (uname(&u) == 0) kernel = std::string(u.sysname) + " " + u.release + " " + u.machine;
  return nlohmann::json{{"cores", std::thread::hardware_concurrency()},
                        {"cpu", cpu},
                        {"kernel", kernel},
                        {"posebench", VersionString()}};
}

double MedianMs(std::vector<double> ms) {
  if (ms.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(ms.begin(), ms.end());
  const std::size_t n = ms.size();
  return n % 2 ? ms[n / 2] : 0.5 * (ms[n / 2 - 1] + ms[n / 2]);
}

ReferenceWorkload::ReferenceWorkload()
    : depth_(240, 320, CV_32F), gray_(240, 320, CV_8U) {
  for (int r = 0; r < depth_.rows; ++r) {
    float* row = depth_.ptr<float>(r);
    std::uint8_t* g = gray_.ptr<std::uint8_t>(r);
    for (int c = 0; c < depth_.cols; ++c) {
      row[c] = 1.0f + 0.001f * static_cast<float>((r * 7 + c * 13) % 2000);
      g[c] = static_cast<std::uint8_t>((r * 31 + c * 17) & 255);
    }
  }
}

double ReferenceWorkload::RunOnceMs() {
  const auto start = std::chrono::steady_clock::now();
  Eigen::Matrix3d moments = Eigen::Matrix3d::Zero();
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int r = 0; r < depth_.rows; ++r) {
    const float* row = depth_.ptr<float>(r);
    for (int c = 0; c < depth_.cols; ++c) {
      const double z = row[c];
      const Eigen::Vector3d p((c - 160.0) * z / 292.5, (r - 120.0) * z / 292.5, z);
      sum += p;
      moments += p * p.transpose();
    }
  }
  cv::medianBlur(gray_, filtered_, 3);
  // Kept, so the compiler cannot drop the work.
  sink_ += moments.trace() + sum.sum() + filtered_.at<std::uint8_t>(100, 100);
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}


}  // namespace posebench::bench
