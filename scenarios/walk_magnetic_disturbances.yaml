# The seed's proposal (BOARD.md sec 8): gyros as a detector of magnetic disturbances. A
# hand-held walk of 60 m east past three steel objects: a parked car (vertical moment,
# 2.5 m to the side, below the hand), a steel door frame (0.8 m to the side) and a lamp
# post. The hand turns the board by a few degrees (yaw wander 3 deg RMS), real heading
# changes that the gyro confirms and a detector must not flag. disturbance.csv (answer key)
# labels every sample whose heading error exceeds 2 deg.
name: walk_magnetic_disturbances
description: 60 m hand-held walk past a car, a door frame and a lamp post (magnetic disturbances).
seed: 1
duration_s: 56
platform: walker
board: thesis2006
temperature_degC: 25.88
origin: {lat_deg: 47.3769, lon_deg: 8.5417, height_m: 408}
path:
  start: [0, 0, 0]
  yaw_deg: 0
  ramp_s: 2.0
  legs:
    - {to: [60, 0, 0], depart_s: 4.0, arrive_s: 53.0}   # 1.22 m/s
walker:
  tilt_wander_deg: 1.5
  yaw_wander_deg: 3.0
  still_until_s: 2.0             # the recording starts with the board at rest (gyro offsets)
magnetic:
  label_threshold_deg: 2.0
  dipoles:
    - {position_m: [15, -2.0, -0.8], moment_Am2: [0, 0, -500]}   # parked car
    - {position_m: [33, 0.9, 0.0], moment_Am2: [20, 0, 0]}       # steel door frame
    - {position_m: [48, -1.5, 1.0], moment_Am2: [0, 0, 150]}     # lamp post
reference_points:
  - {t_s: 0, sigma_m: 0.02}
  - {t_s: 56, sigma_m: 0.02}
v0_mps: [0, 0, 0]
# CI gate (median over seeds; "min_" is a lower limit). Measured, see bench/baseline.json.
expect:
  # issue 15's heel strikes, in-run gyro drift and the place's own field cost the fixed 3 deg
  # gate: false alarms per minute went from 6.4 to 31 (median of seeds 1-10); issue 17 replaces it
  gyro-mag-consistency: {min_detection_f1: 0.6, min_detection_recall: 0.6, detection_false_alarms_per_min: 45.0}
