# A 100 m walk east outdoors, board held flat in the hand (the seed's "parallel" board),
# with a 1 Hz GNSS receiver that loses the sky for 25 s in the middle (an underpass). The
# user knows the start and the end point. Compares the seed's method on its three-point
# footing (start, end) with the same method fed every GNSS fix.
name: walk_straight_100m
description: 100 m hand-held walk east outdoors, 1 Hz GNSS with a 25 s outage, start and end known.
seed: 1
duration_s: 86
platform: walker
board: thesis2006
temperature_degC: 25.88
date_year: 2026.0
origin: {lat_deg: 47.3769, lon_deg: 8.5417, height_m: 408}   # Zurich
path:
  start: [0, 0, 0]
  yaw_deg: 0
  ramp_s: 2.0
  legs:
    - {to: [100, 0, 0], depart_s: 2.0, arrive_s: 82.0}     # about 1.27 m/s
walker:
  tilt_wander_deg: 1.0
  yaw_wander_deg: 0.5
gnss:
  enabled: true
  rate_hz: 1
  white_sigma_h_m: 0.5
  white_sigma_v_m: 1.0
  correlated_sigma_h_m: 1.5       # a consumer receiver in the open: about 2 m horizontal, 1 sigma
  correlated_sigma_v_m: 3.0
  correlation_time_s: 60
  start_utc_s: 36000
  outages:
    - {start_s: 35, end_s: 60}
reference_points:
  - {t_s: 0, sigma_m: 0.02}
  - {t_s: 86, sigma_m: 0.02}
v0_mps: [0, 0, 0]
# CI gate (median over seeds). Measured over seeds 1-10: plain max_error_m 7.2 (p90 13.8),
# with GNSS 3.7 (p90 5.5); outage_drift_pct with GNSS 11.4 (p90 17.0).
expect:
  thesis-parallel-double: {max_error_m: 10.0, final_error_m: 0.1}
  thesis-parallel-double-gnss: {max_error_m: 5.0, final_error_m: 0.1, outage_drift_pct: 15.0}
