// posebench's metrics: each paper's figure as a pure function of per-frame estimates and ground
// truth over plain types (the harness adapts its Estimate / GroundTruth to them). Conventions
// (missing frames, NaN for no data, units, checks) are in stats.h.
//   orientation.h   paper 000 Table 1: DP, torso orientation error mean / SD, sequence average
//   joints.h        paper 001 section 7: ADE, mAP at 0.1 m, per-joint figures, PCK curve
//   angles.h        paper 004 Table 1: per-DOF joint angle error mean / SD
//   floor_posture.h paper 003: floor position L2 error, posture accuracy
//   head_pose.h     paper 002 section III: head yaw success rate by angle bin
//   blobs.h         paper 002: blob detection, classification, identity switches
#pragma once

#include "bench/metrics/angles.h"
#include "bench/metrics/blobs.h"
#include "bench/metrics/floor_posture.h"
#include "bench/metrics/head_pose.h"
#include "bench/metrics/joints.h"
#include "bench/metrics/orientation.h"
#include "bench/metrics/stats.h"
