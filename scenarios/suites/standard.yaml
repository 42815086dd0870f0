description: Every scenario with the default estimators (the README's main job).
scenarios: [thesis_out_and_back, trolley_out_and_back, trolley_rectangle, walk_straight_100m, walk_rectangle, walk_rectangle_outages, walk_circle, walk_figure_eight, walk_waypoints, run_rectangle, walk_magnetic_disturbances, walk_magnetic_sources, stairs_3_floors, car_tunnel]
