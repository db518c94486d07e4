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

double ReferenceWorkloadMs(int repetitions) {
  constexpr int kWidth = 640, kHeight = 480;
  cv::Mat depth(kHeight, kWidth, CV_32F);
  for (int r = 0; r < kHeight; ++r) {
    float* row = depth.ptr<float>(r);
    for (int c = 0; c < kWidth; ++c) row[c] = 1.0f + 0.001f * static_cast<float>((r * 7 + c * 13) % 2000);
  }
  cv::Mat gray(kHeight, kWidth, CV_8U), filtered;
  for (int r = 0; r < kHeight; ++r) {
    for (int c = 0; c < kWidth; ++c) gray.at<std::uint8_t>(r, c) = static_cast<std::uint8_t>((r * 31 + c * 17) & 255);
  }
  std::vector<double> times;
  volatile double sink = 0;
  for (int rep = 0; rep < repetitions; ++rep) {
    const auto start = std::chrono::steady_clock::now();
    Eigen::Matrix3d moments = Eigen::Matrix3d::Zero();
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (int r = 0; r < kHeight; ++r) {
      const float* row = depth.ptr<float>(r);
      for (int c = 0; c < kWidth; ++c) {
        const double z = row[c];
        const Eigen::Vector3d p((c - 320.0) * z / 585.0, (r - 240.0) * z / 585.0, z);
        sum += p;
        moments += p * p.transpose();
      }
    }
    cv::medianBlur(gray, filtered, 5);
    sink = sink + moments.trace() + sum.sum() + filtered.at<std::uint8_t>(100, 100);
    times.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  return MedianMs(times);
}

}  // namespace posebench::bench
