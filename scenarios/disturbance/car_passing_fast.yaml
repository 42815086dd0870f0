# Issue 17: a fast onset. A 60 m pavement walk while a car passes 2 m away at 12 m/s: the
# disturbance rises from nothing to its peak in a third of a second. Outdoors.
name: car_passing_fast
description: 60 m pavement walk while a car passes 2 m away at 12 m/s (fast onset), outdoors.
seed: 1
duration_s: 56
platform: walker
board: thesis2006
temperature_degC: 15.0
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
  still_until_s: 2.0             # the recording starts with the board at rest (gyro zero)
magnetic:
  environment: outdoor
  label_threshold_deg: 2.0
  moving:
    - {from_m: [-100, -2, -0.5], to_m: [200, -2, -0.5], moment_Am2: [400, 0, -500], start_s: 20, end_s: 45}
reference_points:
  - {t_s: 0, sigma_m: 0.02}
  - {t_s: 56, sigma_m: 0.02}
v0_mps: [0, 0, 0]
