# Issue 17: a slow onset. The walker goes 20 m east and waits 30 s at the kerb while a
# delivery truck (2000 A m^2 vertical, 1500 along its length) creeps in from 40 m to stop 3 m away over 25 s: the disturbance
# grows over several seconds, slower than a short window sees; then the walk goes on north,
# away from it. Outdoors.
name: truck_approaching_slow
description: Walk, wait at the kerb while a truck creeps in and stops 3 m away (slow onset), walk on, outdoors.
seed: 1
duration_s: 64
platform: walker
board: thesis2006
temperature_degC: 15.0
origin: {lat_deg: 47.3769, lon_deg: 8.5417, height_m: 408}
path:
  start: [0, 0, 0]
  yaw_deg: 0
  ramp_s: 2.0
  legs:
    - {to: [20, 0, 0], depart_s: 4.0, arrive_s: 21.0}
    - {to: [20, 10, 0], depart_s: 51.0, arrive_s: 60.0}
walker:
  tilt_wander_deg: 1.5
  yaw_wander_deg: 3.0
  still_until_s: 2.0             # the recording starts with the board at rest (gyro zero)
magnetic:
  environment: outdoor
  label_threshold_deg: 2.0
  moving:
    - {from_m: [60, -3, -0.3], to_m: [20, -3, -0.3], moment_Am2: [-1500, 0, -2000], start_s: 21, end_s: 46}
reference_points:
  - {t_s: 0, sigma_m: 0.02}
  - {t_s: 64, sigma_m: 0.02}
v0_mps: [0, 0, 0]
