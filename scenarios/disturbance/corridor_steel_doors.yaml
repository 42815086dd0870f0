# Issue 17: an office corridor, 2 m wide, walked east for 30 m and then north for 12 m round
# its corner: a steel door frame every 5 m on alternating sides (0.9-1.1 m from the hand,
# moments of 30-45 A m^2 as a frame's remanence and induced moment give: 3-9 uT at the hand) and cast-iron
# radiators under the windows (horizontal moments, 0.6 m below the hand). The building's own
# field (environment indoor: 1-3 uT, unlabelled) lies under it all. disturbance.csv labels
# every sample whose heading error from the sources exceeds 2 deg.
name: corridor_steel_doors
description: 42 m corridor walk round a corner past steel door frames and radiators, indoors.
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
  label_threshold_deg: 2.0
  dipoles:
    - {position_m: [5, 1.0, 0.0], moment_Am2: [0, 0, 40]}      # door frames
    - {position_m: [10, -1.0, 0.1], moment_Am2: [25, 0, 15]}
    - {position_m: [15, 1.1, 0.0], moment_Am2: [0, -30, 30]}
    - {position_m: [20, -0.9, -0.1], moment_Am2: [0, 0, -45]}
    - {position_m: [25, 1.0, 0.0], moment_Am2: [25, 25, 0]}
    - {position_m: [31.0, 6, 0.0], moment_Am2: [0, 0, 40]}
    - {position_m: [8, -1.1, -0.6], moment_Am2: [0, 30, 0]}    # radiators
    - {position_m: [18, -1.1, -0.6], moment_Am2: [25, 0, 0]}
    - {position_m: [29.0, 10, -0.6], moment_Am2: [-20, 0, 0]}
reference_points:
  - {t_s: 0, sigma_m: 0.02}
  - {t_s: 46, sigma_m: 0.02}
v0_mps: [0, 0, 0]
