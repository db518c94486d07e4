# The CI suite: what the README's test command runs and checks against the committed baseline
# (reports/baseline/ci). Small on purpose: about 200 frames, well under a minute on 2 cores.
suite: ci
description: CI regression suite (torso orientation, floor position, posture) for the built-in estimators
scenarios:
  - wave_kinect.yaml
  - turn_in_place.yaml
  - ci_sitting.yaml
  - ci_lying.yaml
estimators: [floor_centroid, torso_pca]
check:
  # Results are deterministic: on the same binary and Mesa nothing moves. These tolerances
  # allow rounding and small, deliberate changes; a larger change must rewrite the baseline
  # (posebench baseline) in a commit that says why.
  default_tolerance_percent: 0.5
  tolerances:
    torso_yaw.mean_error_deg: 0.5
    torso_yaw.max_error_deg: 2.0
    floor_position.mean_error_m: 0.005
    floor_position.max_error_m: 0.02
    detection.dp_percent: 1.0
  bounds:
    # Absolute floors, whatever the baseline says: a reference estimator that falls below
    # these is broken, not merely worse.
    detection.dp_percent: {min: 80}
    floor_position.mean_error_m: {max: 0.3}
  # CI machines are shared and noisy: speed fails only when an estimator's cost relative to
  # the reference workload measured in the same run doubles.
  speed_tolerance_ratio: 2.0
