# The seed's trolley (BOARD.md sec 8) turning: pushed twice round a 20 m x 10 m room at
# 0.8 m/s, corners of 1.5 m radius with 1 m clothoids, stopping for 3 s before each corner
# as a trolley steered round a room does; the board turns with the cart (a parallel method
# cannot follow it; a free-board method must). Indoors: no GNSS.
name: trolley_rectangle
description: The serving trolley pushed round a 20 m x 10 m room twice, 0.8 m/s, stopping at the corners, indoors.
seed: 1
duration_s: 192
platform: trolley
physics_dt_s: 0.002             # the wheels' 8-20 Hz vibration: 2.5 ms leaves 5.7 cm per minute in a full strapdown of the truth
board: thesis2006
temperature_degC: 18.0
origin: {lat_deg: 47.3769, lon_deg: 8.5417, height_m: 408}
path:
  start: [0, 0, 0]
  yaw_deg: 0                     # the first side runs east
  ramp_s: 2.0
  route: {shape: rectangle, length_m: 20, width_m: 10, corner_radius_m: 1.5, transition_m: 1.0, laps: 2, speed_mps: 0.8, depart_s: 3.0, stop_at_corners_s: 3.0}
walker:
  still_until_s: 2.0
trolley:
  floor_slope_rms_mrad: 2.0     # a finished floor, not level: DIN 18202 group 3 allows 4 mm under a 1 m straightedge (docs/realism.md)
  floor_tilt_deg: 0.03
  heading_wander_deg: 0.05
  vibration_rms_mps2: 0.3
reference_points:
  - {t_s: 0, sigma_m: 0.02}
  - {t_s: 192, sigma_m: 0.02}
v0_mps: [0, 0, 0]
# indoors: the building's steel perturbs the Earth field (sensormodel/magnetic_environment.h)
magnetic:
  environment: indoor
