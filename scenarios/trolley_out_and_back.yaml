# The seed's out-and-back on a serving trolley: the board fixed flat on the cart, truly
# parallel (BOARD.md sec 8 names the trolley as the first experiment to do). Floor: a smooth
# indoor floor that tilts the cart by 0.03 deg RMS at low frequency; the wheels shake it by
# 0.3 m/s^2 RMS at 8-20 Hz while it rolls (averaged out by the integration).
name: trolley_out_and_back
description: The seed's 10 m out-and-back on a trolley (board fixed flat, smooth floor), 38 s.
seed: 1
duration_s: 38
platform: trolley
physics_dt_s: 0.002             # the wheels' 8-20 Hz vibration: 2.5 ms leaves 5.7 cm per minute in a full strapdown of the truth
board: thesis2006
temperature_degC: 25.88
origin: {lat_deg: 47.3769, lon_deg: 8.5417, height_m: 408}
path:
  start: [0, 0, 0]
  yaw_deg: 0
  ramp_s: 1.5
  legs:
    - {to: [10, 0, 0], depart_s: 1.0, arrive_s: 16.0}
    - {to: [0, 0, 0], depart_s: 18.0, arrive_s: 37.0}   # pushed back without turning
trolley:
  floor_slope_rms_mrad: 2.0     # a finished floor, not level: DIN 18202 group 3 allows 4 mm under a 1 m straightedge (docs/realism.md)
  floor_tilt_deg: 0.03
  heading_wander_deg: 0.05
  vibration_rms_mps2: 0.3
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
# CI gate (median over seeds): issue 5's target for a truly parallel board is 0.3 m.
# Measured over seeds 1-10: max_error_m 0.15 (p90 0.21), final_error_m 0.04.
expect:
  # issue 15: indoors (the room's own field turns the start's heading) and the board complete
  # (misalignment, in-run drift): the median over seeds 1-10 went from 0.13 to 0.58 m, that of
  # seeds 1-2 (the gate's own tests) is 1.01 m; on a real floor (sim/floor_surface.h, 2026-12-25)
  # the median over seeds 1-10 is 0.81 m
  thesis-parallel-double: {max_error_m: 1.5, final_error_m: 0.1}
# indoors: the building's steel perturbs the Earth field (sensormodel/magnetic_environment.h)
magnetic:
  environment: indoor
