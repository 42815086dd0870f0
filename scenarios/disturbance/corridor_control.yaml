# Issue 17's false-alarm control for corridor_steel_doors: the same walk through the same
# building (environment indoor), without the doors and radiators. Every flag is a false alarm.
name: corridor_control
description: The corridor walk without its steel doors and radiators (false-alarm control), indoors.
seed: 1
duration_s: 46
platform: walker
board: thesis2006
temperature_degC: 22.0
origin: {lat_deg: 47.3769, lon_deg: 8.5417, height_m: 408}
path:
  start: [0, 0, 0]
  yaw_deg: 0
  ramp_s: 2.0
  legs:
    - {to: [30, 0, 0], depart_s: 4.0, arrive_s: 29.0}
    - {to: [30, 12, 0], depart_s: 30.5, arrive_s: 41.0}
walker:
  tilt_wander_deg: 1.5
  yaw_wander_deg: 3.0
  still_until_s: 2.0             # the recording starts with the board at rest (gyro zero)
magnetic:
  environment: indoor
reference_points:
  - {t_s: 0, sigma_m: 0.02}
  - {t_s: 46, sigma_m: 0.02}
v0_mps: [0, 0, 0]
