// The report's copy of paper 000's Table 1 ("Comparative statistics"): per test case and on
// average, DP, mean and standard deviation of the torso-yaw error, the paper's method and
// OpenNI as published beside this run's torso_rgbd (posebench's implementation of the
// paper's method) and kinect_skeleton (the simulated OpenNI / NiTE tracker,
// sim/sensors/kinect_skeleton.h), in the paper's layout: a row per test case, the three
// figures each with its four columns.
#pragma once

#include <string>

#include "bench/report/model.h"
#include "bench/report/published.h"
#include "bench/report/tables.h"

namespace posebench::bench::report {

/// The scenario of paper 000's test case n: "paper000_test_case_<n>" (scenarios/paper000/).
std::string Paper000TestCaseScenario(int n);

/// Appends the table (HTML and Markdown) when the run has at least one of the six test
/// cases; nothing otherwise. The "Average" row is the mean of the test cases' values over the
/// cases with a value (the paper's OpenNI average leaves out its cases 5 and 6, where OpenNI
/// found nobody); this run's average is over the test cases the run has.
void WritePaper000Table1(const Model& m, const PublishedFigures& published, Output* out);

}  // namespace posebench::bench::report
