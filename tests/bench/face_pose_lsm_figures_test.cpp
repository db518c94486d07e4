// Paper 002's head-pose figures: the issue's 15 deg success threshold, the success rate per
// 10 deg bin of |true yaw| in the scorer's summary, and the report's success-by-angle table
// beside what the paper says of each bin.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "algorithms/common/rotation.h"
#include "bench/metrics/head_pose.h"
#include "bench/report/head_pose_table.h"
#include "bench/report/published.h"
#include "bench/report/published_comparison.h"
#include "bench/scoring.h"

namespace posebench::bench {
namespace {

using common::DegToRad;

std::vector<sim::PersonTruth> HeadTruth(double head_yaw_deg) {
  sim::PersonTruth p;
  p.joints_world_m.fill(Eigen::Vector3d::Zero());
  p.end_sites_world_m.fill(Eigen::Vector3d::Zero());
  p.person_id = 1;
  sim::PersonView v;
  v.joints_camera_m.fill(Eigen::Vector3d::Zero());
  v.joints_px.fill(Eigen::Vector2d::Zero());
  v.head_yaw_rad = DegToRad(head_yaw_deg);
  v.mask_pixels = 500;
  p.views.push_back(v);
  return {p};
}

common::Estimate HeadYaw(double deg) {
  common::Estimate e;
  e.valid = true;
  e.AddPerson().head_yaw_rad = DegToRad(deg);
  return e;
}

double Value(const std::vector<Figure>& figures, const std::string& name) {
  for (const Figure& f : figures) {
    if (f.name == name) return f.value;
  }
  ADD_FAILURE() << "no figure " << name;
  return std::nan("");
}

TEST(FacePoseLsmFiguresTest, TheSuccessThresholdIsTheIssues15Degrees) {
  EXPECT_EQ(metrics::kDefaultHeadPoseSuccessThresholdDeg, 15.0);
  EXPECT_EQ(ScoringOptions{}.head_success_threshold_deg, 15.0);
}

TEST(FacePoseLsmFiguresTest, SuccessIsCountedPerTenDegreeBinOfTheTrueYawsMagnitude) {
  SequenceScorer s(common::OutputSet(common::Output::kHeadYaw));
  std::string error;
  // Bin 0-10: errors 3 and 14 (both within 15), bin 20-30 (true -25): 20 off and a miss, bin
  // 110-120: one 12 off (a success at 15 deg, not at the old 10).
  const std::pair<double, std::optional<double>> frames[] = {
      {2.0, 5.0}, {-4.0, 10.0}, {-25.0, -5.0}, {25.0, std::nullopt}, {115.0, 127.0}};
  int i = 0;
  for (const auto& [truth, estimate] : frames) {
    const std::optional<common::Estimate> e = estimate ? std::optional(HeadYaw(*estimate)) : std::nullopt;
    ASSERT_TRUE(s.Add(i++, e, HeadTruth(truth), 1, &error)) << error;
  }
  const std::vector<Figure> f = s.Summary();
  EXPECT_DOUBLE_EQ(Value(f, "head_yaw.success_percent"), 60.0);
  EXPECT_DOUBLE_EQ(Value(f, "head_yaw.success_000_010_percent"), 100.0);
  EXPECT_DOUBLE_EQ(Value(f, "head_yaw.success_020_030_percent"), 0.0);
  EXPECT_DOUBLE_EQ(Value(f, "head_yaw.success_110_120_percent"), 100.0);
  EXPECT_TRUE(std::isnan(Value(f, "head_yaw.success_050_060_percent")));  // no frame there
  int bins = 0;
  for (const Figure& fig : f) {
    if (fig.name.rfind("head_yaw.success_", 0) == 0 && fig.name != "head_yaw.success_percent") {
      ++bins;
      EXPECT_EQ(fig.unit, "%");
      EXPECT_FALSE(fig.lower_is_better);
    }
  }
  EXPECT_EQ(bins, 18);
  EXPECT_EQ(HeadYawBinFigure(170, 180), "head_yaw.success_170_180_percent");
}

// A model of one run: one scenario, face_pose_lsm with its bin figures.
struct OneRun {
  nlohmann::json figures = nlohmann::json::object();
  nlohmann::json doc = nlohmann::json::object();
  report::Model model;
  OneRun() {
    for (int lower = 0; lower < 180; lower += 10) {
      figures[HeadYawBinFigure(lower, lower + 10)] = {{"value", lower < 120 ? 95.0 - lower / 4.0 : 20.0},
                                                      {"unit", "%"}, {"better", "higher"}};
    }
    figures["head_yaw.success_percent"] = {{"value", 80.0}, {"unit", "%"}, {"better", "higher"}};
    report::ScenarioGroup& g = model.scenarios.emplace_back();
    g.name = "paper002_head_turning_normal";
    report::Pair& p = g.pairs.emplace_back();
    p.scenario = g.name;
    p.estimator = "face_pose_lsm";
    p.paper = "002";
    p.doc = &doc;
    p.figures = &figures;
  }
};

TEST(FacePoseLsmFiguresTest, TheReportPrintsSuccessByAngleBesideWhatThePaperSays) {
  EXPECT_EQ(report::PaperHeadYawSuccessText(0, 10), "> 50");
  EXPECT_EQ(report::PaperHeadYawSuccessText(110, 120), "> 50");
  EXPECT_EQ(report::PaperHeadYawSuccessText(120, 130), "");
  const OneRun run;
  report::Output out;
  report::WriteHeadYawSuccessByAngle(run.model, &out);
  const std::string& md = out.markdown;
  EXPECT_NE(md.find("#### Head yaw: success by angle"), std::string::npos) << md;
  EXPECT_NE(md.find("| true yaw, either way (deg) | paper 002, section III: paper's method (%) | this run: face_pose_lsm, "
                    "scenario paper002_head_turning_normal (%) |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| 0-10 | > 50 | 95.00 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 110-120 | > 50 | 67.50 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 120-130 |  | 20.00 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 170-180 |  | 20.00 |"), std::string::npos) << md;
  EXPECT_NE(out.html.find("<h4>Head yaw: success by angle</h4>"), std::string::npos);
  // A run without the bin figures gets no table.
  report::Model empty;
  report::Output nothing;
  report::WriteHeadYawSuccessByAngle(empty, &nothing);
  EXPECT_TRUE(nothing.markdown.empty());
}

TEST(FacePoseLsmFiguresTest, TheTableStandsInThePublishedComparisonsHeadYawSection) {
  report::PublishedFigures published;
  std::string error;
  ASSERT_TRUE(report::LoadPublishedFigures(report::DefaultPublishedFiguresPath(), &published, &error)) << error;
  const OneRun run;
  report::Output out;
  report::WritePublishedComparison(run.model, &published, &out);
  const auto section = out.markdown.find("### Head yaw (head_yaw)");
  const auto table = out.markdown.find("#### Head yaw: success by angle");
  ASSERT_NE(section, std::string::npos) << out.markdown;
  ASSERT_NE(table, std::string::npos) << out.markdown;
  EXPECT_LT(section, table);
  // Exactly once, and before the next family's section.
  EXPECT_EQ(out.markdown.find("#### Head yaw: success by angle", table + 1), std::string::npos);
  const auto next = out.markdown.find("\n### ", section + 1);
  if (next != std::string::npos) EXPECT_LT(table, next);
}

}  // namespace
}  // namespace posebench::bench
