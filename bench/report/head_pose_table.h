// The report's success-by-angle table of paper 002's head-pose evaluation: this run's head-yaw
// success rate per 10 deg bin of |true yaw| (the figures head_yaw.success_LLL_UUU_percent,
// bench/scoring.h) beside what the paper says of each bin. The paper plots the rates (its
// reference [21]) and says in words only that they are high for low angles and "more than
// 50%" up to 120 deg: its column reads "> 50" for the bins up to 120 deg and is blank above.
#pragma once

#include <string>

#include "bench/report/model.h"
#include "bench/report/tables.h"

namespace posebench::bench::report {

/// What paper 002 says of the bin [lower_deg, upper_deg) of |true yaw|: "> 50" up to 120 deg,
/// "" above.
std::string PaperHeadYawSuccessText(double lower_deg, double upper_deg);

/// Appends the table (HTML and Markdown) when some pair of the run has the bin figures;
/// nothing otherwise.
void WriteHeadYawSuccessByAngle(const Model& m, Output* out);

}  // namespace posebench::bench::report
