#include "algorithms/torso_pca/torso_pca.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

#include "algorithms/common/rotation.h"

namespace posebench::torso_pca {

bool Options::IsValid(std::string* error) const {
  if (!segmenter.IsValidAsMember(error)) return false;
  if (!(band_low >= 0.0) || !(band_high > band_low) || !(band_high <= 1.0)) {
    if (error) *error = "need 0 <= band_low < band_high <= 1";
    return false;
  }
  if (min_torso_points < 3) {
    if (error) *error = "min_torso_points must be >= 3";
    return false;
  }
  return true;
}

std::vector<common::OptionField> Options::Fields() {
  std::vector<common::OptionField> fields = {
      {"band_low", "fraction of top height", "lower edge of the torso band", &band_low},
      {"band_high", "fraction of top height", "upper edge of the torso band", &band_high},
      {"min_torso_points", "", "fewest torso-band points for an estimate", &min_torso_points},
  };
  common::AppendOptionFields("segmenter.", segmenter.Fields(), &fields);
  return fields;
}

TorsoPcaEstimator::TorsoPcaEstimator(const Options& options)
    : DescribedEstimator(options), segmenter_(options.segmenter) {}

void TorsoPcaEstimator::Reset(const common::Background&) { segmenter_.Reset(); }

common::Estimate TorsoPcaEstimator::Process(const common::Observation& observation) {
  common::Estimate estimate;
  const common::PersonPoints* found = segmenter_.FindFor(observation, &estimate);
  if (found == nullptr) return estimate;
  const common::PersonPoints& person = *found;

  // Floor-plane (x, z) moments of the torso band, its largest connected part: a chair's back
  // behind a person who leans forward to sit down shares the band, not the torso.
  const std::vector<Eigen::Vector3f>& band = segmenter_.BandCluster(
      options_.band_low * person.top_height_m, options_.band_high * person.top_height_m);
  int n = 0;
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  Eigen::Matrix2d second = Eigen::Matrix2d::Zero();
  for (const Eigen::Vector3f& p : band) {
    const Eigen::Vector2d xz(p.x(), p.z());
    ++n;
    sum += xz;
    second += xz * xz.transpose();
  }
  if (n < options_.min_torso_points) {
    estimate.Fail(common::Failure::kTooFewPoints,
                  std::to_string(n) + " torso-band points < min_torso_points " +
                      std::to_string(options_.min_torso_points));
    return estimate;
  }
  const Eigen::Vector2d mean = sum / n;
  const Eigen::Matrix2d cov = second / n - mean * mean.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
  // The shoulders' line is the major axis; the facing direction is perpendicular to it, on the
  // camera's side (depth sees the front or the back, and cannot tell which).
  const Eigen::Vector2d left_right = eig.eigenvectors().col(1);
  Eigen::Vector2d forward(-left_right.y(), left_right.x());
  const Eigen::Vector2d to_camera(person.camera_center_world_m.x() - mean.x(),
                                  person.camera_center_world_m.z() - mean.y());
  if (forward.dot(to_camera) < 0.0) forward = -forward;
  // Headings about +Y: 0 = +Z, + towards +X, i.e. counter-clockwise seen from above, the sense
  // of a turn to the person's own left.
  const double heading = std::atan2(forward.x(), forward.y());
  const double camera_heading = std::atan2(to_camera.x(), to_camera.y());
  common::PersonEstimate& found_person = estimate.AddPerson(person.camera_index);
  found_person.torso_yaw_rad = common::WrapAngle(heading - camera_heading);
  found_person.floor_position_world_m = Eigen::Vector3d(mean.x(), 0.0, mean.y());
  estimate.valid = true;
  return estimate;
}

}  // namespace posebench::torso_pca
