# Magnetic disturbances that move, spread or ride along (issue 4): the seed's board on a
# hand-held walk of 60 m east along a street. A tram passes on the far track (8 m to the
# north, a large vertical moment, 25 s to go by), the walk crosses a buried steel beam (an
# extended source, smooth in space), and from 40 s to 48 s the user holds a phone with a
# magnetic clasp against the board (a magnet riding on the board: the field turns with it).
# The 16-bit modern board would see the same; this one is the seed's. disturbance.csv
# labels every sample whose heading error exceeds 2 deg.
name: walk_magnetic_sources
description: 60 m walk past a passing tram, over a buried steel beam, with a magnet held to the board for 8 s.
seed: 1
duration_s: 56
platform: walker
board: thesis2006
temperature_degC: 20.0
origin: {lat_deg: 47.3769, lon_deg: 8.5417, height_m: 408}
path:
  start: [0, 0, 0]
  yaw_deg: 0
  ramp_s: 2.0
  legs:
    - {to: [60, 0, 0], depart_s: 4.0, arrive_s: 53.0}
walker:
  tilt_wander_deg: 1.5
  yaw_wander_deg: 3.0
  still_until_s: 2.0
magnetic:
  label_threshold_deg: 2.0
  moving:
    - {from_m: [-60, 8, 0.5], to_m: [120, 8, 0.5], moment_Am2: [0, 0, -20000], start_s: 10, end_s: 35}   # tram
  structures:
    - {from_m: [22, -6, -1.0], to_m: [22, 6, -1.0], moment_per_m_Am: [0, 0, 25], spacing_m: 0.2}      # steel beam under the pavement
  board_magnets:
    - {offset_b_m: [0.04, 0.02, 0.0], moment_b_Am2: [0.003, 0, 0], start_s: 40, end_s: 48}           # phone clasp
reference_points:
  - {t_s: 0, sigma_m: 0.02}
  - {t_s: 56, sigma_m: 0.02}
v0_mps: [0, 0, 0]
# CI gate (median over seeds; "min_" is a lower limit). Measured over seeds 1-10: F1 0.97,
# latency 0.10 s, 0 false alarms per minute (p90 2.1).
expect:
  gyro-mag-consistency: {min_detection_f1: 0.8, min_detection_recall: 0.8, detection_false_alarms_per_min: 10.0}
