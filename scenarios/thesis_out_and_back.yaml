# The seed's experiment (BOARD.md sec 7): a person holds the board flat in the hand, walks
# along x from 0 to a reference point at x = 10 m, reached at t = 16 s, and back to 0
# without turning (the board keeps its heading: the seed's "parallel" board), 38 s in all,
# v0 = 0. Known to the user: start, reference point and end.
name: thesis_out_and_back
description: The seed's hand-held 10 m out-and-back walk (flat hold, no turn), 38 s.
seed: 1
duration_s: 38
platform: walker
board: thesis2006
temperature_degC: 25.88          # the seed's calibration temperature (indoors)
origin: {lat_deg: 47.3769, lon_deg: 8.5417, height_m: 408}   # Zurich
path:
  start: [0, 0, 0]
  yaw_deg: 0                     # board x axis points east, the walking direction
  ramp_s: 1.5
  legs:
    - {to: [10, 0, 0], depart_s: 1.0, arrive_s: 16.0}
    - {to: [0, 0, 0], depart_s: 18.0, arrive_s: 37.0}   # walks back without turning
walker:
  tilt_wander_deg: 1.0           # a hand holding a board level drifts by about a degree
  yaw_wander_deg: 0.5
# GNSS as if the walk were outdoors (the seed's was not): 1 Hz fixes for the -gnss
# variants, which use them besides the three points; the other estimators ignore them.
gnss:
  enabled: true
  rate_hz: 1
  white_sigma_h_m: 0.5
  white_sigma_v_m: 1.0
  correlated_sigma_h_m: 1.5
  correlated_sigma_v_m: 3.0
  correlation_time_s: 60
  start_utc_s: 36000
reference_points:
  - {t_s: 0, sigma_m: 0.02}
  - {t_s: 16, sigma_m: 0.02}
  - {t_s: 38, sigma_m: 0.02}
v0_mps: [0, 0, 0]
# CI gate (median over seeds). Measured over seeds 1-10: max_error_m 0.77 (p90 6.0),
# final_error_m 0.04; the hand-held walk spreads widely between seeds (seed 3: 39.5 m, the
# seed's "swings out to about 30 m"), so the median is gated, and tightly by the baseline.
expect:
  # issue 15 put the walk indoors (the start's magnetometer heading is off by the room's own
  # field, 1.6 uT) and completed the board: the median over seeds 1-10 went from 0.79 to 1.78 m
  thesis-parallel-double: {max_error_m: 2.5, final_error_m: 0.1}
# indoors: the building's steel perturbs the Earth field (sensormodel/magnetic_environment.h)
magnetic:
  environment: indoor
