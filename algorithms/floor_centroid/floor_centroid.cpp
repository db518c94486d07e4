#include "algorithms/floor_centroid/floor_centroid.h"

namespace posebench::floor_centroid {

bool Options::IsValid(std::string* error) const {
  if (!segmenter.IsValidAsMember(error)) return false;
  if (!(lying_max_height_m > 0.0) || !(sitting_max_height_m > lying_max_height_m)) {
    if (error) *error = "need 0 < lying_max_height_m < sitting_max_height_m";
    return false;
  }
  return true;
}

std::vector<common::OptionField> Options::Fields() {
  std::vector<common::OptionField> fields = {
      {"lying_max_height_m", "m", "a top lower than this above the floor is lying",
       &lying_max_height_m},
      {"sitting_max_height_m", "m", "a top lower than this (and not lying) is sitting",
       &sitting_max_height_m},
  };
  common::AppendOptionFields("segmenter.", segmenter.Fields(), &fields);
  return fields;
}

FloorCentroidEstimator::FloorCentroidEstimator(const Options& options)
    : DescribedEstimator(options), segmenter_(options.segmenter) {}

void FloorCentroidEstimator::Reset(const common::Background&) { segmenter_.Reset(); }

common::Estimate FloorCentroidEstimator::Process(const common::Observation& observation) {
  common::Estimate estimate;
  const common::PersonPoints* found = segmenter_.FindFor(observation, &estimate);
  if (found == nullptr) return estimate;
  const common::PersonPoints& person = *found;
  common::PersonEstimate& found_person = estimate.AddPerson(person.camera_index);
  found_person.floor_position_world_m =
      Eigen::Vector3d(person.centroid_world_m.x(), 0.0, person.centroid_world_m.z());
  if (person.top_height_m < options_.lying_max_height_m) {
    found_person.posture = common::Posture::kLying;
  } else if (person.top_height_m < options_.sitting_max_height_m) {
    found_person.posture = common::Posture::kSitting;
  } else {
    found_person.posture = common::Posture::kStanding;
  }
  estimate.valid = true;
  return estimate;
}

}  // namespace posebench::floor_centroid
