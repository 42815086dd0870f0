description: Every scenario with the default estimators (the README's main job).
scenarios: [thesis_out_and_back, trolley_out_and_back, walk_straight_100m, walk_magnetic_disturbances, walk_magnetic_sources, stairs_3_floors]
