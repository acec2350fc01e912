# Made by: physplan-scene generate --name lane-100 --room 300,300 --cubes 100 --cube-size 8,14 --cube-mass 0.2,1 --fixed-share 0.1 --constrained-share 0.2 --walls 2 --robot-radius 10 --start -120,120 --goal 120,-120 --gap 1 --lane 30 --seed 1
# free path with nothing moved: yes (flood fill, 1-unit cells)
# Random cubes in a walled room, placed without overlap (physplan/physics/scene_generator.hpp);
# the free-path line above is the flood fill's answer (physplan/physics/free_path.hpp).
length_unit: mm
description: "lane-100: 100 cubes (70 free, 20 constrained, 10 fixed), 2 walls, a lane 30 wide kept clear from start to goal, seed 1"

world:
  gravity: [0, 0, -9.8]
  ode_step: 0.07
  solver: step
  erp: 0.8
  cfm: 1.0e-5
  contact: {soft_erp: 0.8, soft_cfm: 1.0e-6, max_contacts_per_pair: 4}
  friction:
    default: 0.15
    pairs:
      - {between: [robot, floor], mu: 0.0}

robot:
  radius: 10
  mass: 1
  start: [-120, 120]

goal:
  position: [120, -120]
  radius: 10

bodies:
  - {name: room_south, shape: box, size: [300, 2, 50], pose: [0, -150, 0], category: fixed}
  - {name: room_north, shape: box, size: [300, 2, 50], pose: [0, 150, 0], category: fixed}
  - {name: room_west, shape: box, size: [2, 300, 50], pose: [-150, 0, 0], category: fixed}
  - {name: room_east, shape: box, size: [2, 300, 50], pose: [150, 0, 0], category: fixed}
  - {name: wall_1, shape: box, size: [68, 6, 20], pose: [-14.64, -143.69, 0], category: fixed}
  - {name: wall_2, shape: box, size: [6, 94.2, 20], pose: [-123.16, 16.85, 0], category: fixed}
  - {name: cube_001, shape: box, size: [12.7, 12.7, 12.7], pose: [-24.4, -75.07, 20], mass: 0.43, category: free}
  - {name: cube_002, shape: box, size: [12.8, 12.8, 12.8], pose: [-69.02, -64.19, 43], mass: 0.8, category: constrained, axis: x, axis_frame: world}
  - {name: cube_003, shape: box, size: [10.7, 10.7, 10.7], pose: [-53.47, -116.05, 28], mass: 0.3, category: free}
  - {name: cube_004, shape: box, size: [8.4, 8.4, 8.4], pose: [44.34, 87.06, 63], mass: 0.51, category: constrained, axis: y, axis_frame: world}
  - {name: cube_005, shape: box, size: [11.2, 11.2, 11.2], pose: [-92.89, 29.1, 36], mass: 0.91, category: free}
  - {name: cube_006, shape: box, size: [10.2, 10.2, 10.2], pose: [-65.02, 115.59, 3], mass: 0.41, category: free}
  - {name: cube_007, shape: box, size: [12.8, 12.8, 12.8], pose: [15.24, 68.65, 44], mass: 0.21, category: free}
  - {name: cube_008, shape: box, size: [10.7, 10.7, 10.7], pose: [-132.98, -92.43, 16], mass: 0.21, category: constrained, axis: x, axis_frame: world}
  - {name: cube_009, shape: box, size: [8.5, 8.5, 8.5], pose: [-109.75, -80.69, 0], mass: 0.93, category: free}
  - {name: cube_010, shape: box, size: [10.9, 10.9, 10.9], pose: [138.43, 48.29, 22], mass: 0.63, category: constrained, axis: x, axis_frame: world}
  - {name: cube_011, shape: box, size: [11.6, 11.6, 11.6], pose: [56.45, 66.23, 51], mass: 0.57, category: free}
  - {name: cube_012, shape: box, size: [11.8, 11.8, 11.8], pose: [119.07, 51.94, 70], mass: 0.49, category: free}
  - {name: cube_013, shape: box, size: [8.1, 8.1, 8.1], pose: [-1.68, 68.61, 13], mass: 0.82, category: constrained, axis: x, axis_frame: world}
  - {name: cube_014, shape: box, size: [9.6, 9.6, 9.6], pose: [81.96, -7.85, 13], mass: 0.97, category: free}
  - {name: cube_015, shape: box, size: [13.4, 13.4, 13.4], pose: [41.75, 113.89, 61], mass: 0.81, category: free}
  - {name: cube_016, shape: box, size: [8.3, 8.3, 8.3], pose: [-69.49, 136.26, 78], mass: 0.26, category: free}
  - {name: cube_017, shape: box, size: [9.7, 9.7, 9.7], pose: [65.38, 44.5, 37], mass: 0.67, category: free}
  - {name: cube_018, shape: box, size: [10.1, 10.1, 10.1], pose: [49.55, 49.31, 45], mass: 0.45, category: free}
  - {name: cube_019, shape: box, size: [9.3, 9.3, 9.3], pose: [72.04, -104.46, 72], mass: 0.83, category: free}
  - {name: cube_020, shape: box, size: [10.5, 10.5, 10.5], pose: [93.05, 106.83, 11], mass: 0.9, category: free}
  - {name: cube_021, shape: box, size: [10.4, 10.4, 10.4], pose: [-96.1, -10.57, 62], mass: 0.67, category: free}
  - {name: cube_022, shape: box, size: [13.6, 13.6, 13.6], pose: [-53.13, 8.57, 19], mass: 0.94, category: free}
  - {name: cube_023, shape: box, size: [10.7, 10.7, 10.7], pose: [-4.48, 122.41, 57], mass: 0.71, category: free}
  - {name: cube_024, shape: box, size: [11.5, 11.5, 11.5], pose: [-87.29, -86.87, 44], mass: 0.59, category: free}
  - {name: cube_025, shape: box, size: [13.2, 13.2, 13.2], pose: [-68.34, -14.26, 82], mass: 0.65, category: free}
  - {name: cube_026, shape: box, size: [12.5, 12.5, 12.5], pose: [61.57, -124.61, 9], mass: 0.25, category: constrained, axis: x, axis_frame: world}
  - {name: cube_027, shape: box, size: [9.1, 9.1, 9.1], pose: [27.18, 117.37, 75], mass: 0.96, category: free}
  - {name: cube_028, shape: box, size: [10.8, 10.8, 10.8], pose: [-107.11, 25.19, 40], mass: 0.73, category: free}
  - {name: cube_029, shape: box, size: [10.6, 10.6, 10.6], pose: [9.55, -71.75, 43], mass: 0.92, category: free}
  - {name: cube_030, shape: box, size: [11.9, 11.9, 11.9], pose: [22.71, 92.11, 6], mass: 0.93, category: free}
  - {name: cube_031, shape: box, size: [9.3, 9.3, 9.3], pose: [112.33, 95.77, 74], mass: 0.3, category: free}
  - {name: cube_032, shape: box, size: [8.6, 8.6, 8.6], pose: [-6.15, -89.74, 83], mass: 0.5, category: free}
  - {name: cube_033, shape: box, size: [11, 11, 11], pose: [84.78, 129.7, 18], mass: 0.47, category: free}
  - {name: cube_034, shape: box, size: [11.7, 11.7, 11.7], pose: [91.44, 49.42, 89], mass: 0.92, category: free}
  - {name: cube_035, shape: box, size: [12.4, 12.4, 12.4], pose: [-19.15, -27.72, 42], mass: 0.96, category: free}
  - {name: cube_036, shape: box, size: [13.3, 13.3, 13.3], pose: [77.49, 73.51, 32], mass: 0.6, category: constrained, axis: x, axis_frame: world}
  - {name: cube_037, shape: box, size: [11.2, 11.2, 11.2], pose: [-31.06, -46.75, 47], mass: 0.31, category: constrained, axis: y, axis_frame: world}
  - {name: cube_038, shape: box, size: [12.3, 12.3, 12.3], pose: [132.23, -71.44, 39], mass: 0.6, category: free}
  - {name: cube_039, shape: box, size: [8.9, 8.9, 8.9], pose: [59.16, -1.09, 63], mass: 0.42, category: free}
  - {name: cube_040, shape: box, size: [13.8, 13.8, 13.8], pose: [118.84, -19.92, 43], mass: 0.72, category: free}
  - {name: cube_041, shape: box, size: [10, 10, 10], pose: [-10.02, 82.29, 48], mass: 0.82, category: constrained, axis: y, axis_frame: world}
  - {name: cube_042, shape: box, size: [12.2, 12.2, 12.2], pose: [64.01, 14.84, 62], mass: 0.9, category: free}
  - {name: cube_043, shape: box, size: [10.1, 10.1, 10.1], pose: [34.22, 137.89, 48], mass: 0.54, category: constrained, axis: x, axis_frame: world}
  - {name: cube_044, shape: box, size: [12.6, 12.6, 12.6], pose: [-31.17, -118.1, 62], mass: 0.99, category: constrained, axis: y, axis_frame: world}
  - {name: cube_045, shape: box, size: [11.6, 11.6, 11.6], pose: [-12.85, 104.18, 75], mass: 0.23, category: free}
  - {name: cube_046, shape: box, size: [8.2, 8.2, 8.2], pose: [46.66, -133.52, 57], mass: 0.45, category: free}
  - {name: cube_047, shape: box, size: [11.1, 11.1, 11.1], pose: [87.26, 11.34, 27], mass: 0.44, category: free}
  - {name: cube_048, shape: box, size: [9.3, 9.3, 9.3], pose: [55.56, -13.47, 69], mass: 0.37, category: constrained, axis: y, axis_frame: world}
  - {name: cube_049, shape: box, size: [13.7, 13.7, 13.7], pose: [-106.49, -108.14, 48], mass: 0.32, category: free}
  - {name: cube_050, shape: box, size: [11.6, 11.6, 11.6], pose: [30.3, 51.21, 50], mass: 0.37, category: free}
  - {name: cube_051, shape: box, size: [11.8, 11.8, 11.8], pose: [3.9, 139.58, 83], mass: 0.71, category: free}
  - {name: cube_052, shape: box, size: [11.4, 11.4, 11.4], pose: [-112.05, 76.94, 10], mass: 0.77, category: free}
  - {name: cube_053, shape: box, size: [12.9, 12.9, 12.9], pose: [17.65, -110.49, 69], mass: 0.97, category: free}
  - {name: cube_054, shape: box, size: [11.6, 11.6, 11.6], pose: [-85.18, 53.24, 45], category: fixed}
  - {name: cube_055, shape: box, size: [8.9, 8.9, 8.9], pose: [-82.06, -37.6, 87], mass: 0.31, category: free}
  - {name: cube_056, shape: box, size: [11.6, 11.6, 11.6], pose: [-25.89, 119.86, 1], mass: 0.34, category: free}
  - {name: cube_057, shape: box, size: [10, 10, 10], pose: [-32.48, -133.73, 87], category: fixed}
  - {name: cube_058, shape: box, size: [12.5, 12.5, 12.5], pose: [-52.68, -42.76, 59], category: fixed}
  - {name: cube_059, shape: box, size: [8.3, 8.3, 8.3], pose: [115.86, 9.06, 22], mass: 0.73, category: constrained, axis: x, axis_frame: world}
  - {name: cube_060, shape: box, size: [9.9, 9.9, 9.9], pose: [-41.23, -104.52, 87], mass: 1, category: free}
  - {name: cube_061, shape: box, size: [9.3, 9.3, 9.3], pose: [118.7, -86.21, 68], mass: 0.5, category: free}
  - {name: cube_062, shape: box, size: [9.4, 9.4, 9.4], pose: [107.12, 79.34, 44], mass: 0.61, category: free}
  - {name: cube_063, shape: box, size: [13.5, 13.5, 13.5], pose: [138.72, -88.24, 17], mass: 0.32, category: constrained, axis: y, axis_frame: world}
  - {name: cube_064, shape: box, size: [13, 13, 13], pose: [110.21, -44.39, 22], mass: 0.65, category: free}
  - {name: cube_065, shape: box, size: [9.1, 9.1, 9.1], pose: [-131.83, -109.97, 67], mass: 0.56, category: free}
  - {name: cube_066, shape: box, size: [9.3, 9.3, 9.3], pose: [109.76, 27.14, 68], mass: 0.89, category: free}
  - {name: cube_067, shape: box, size: [8.5, 8.5, 8.5], pose: [35.09, -110.52, 49], mass: 0.3, category: free}
  - {name: cube_068, shape: box, size: [11.5, 11.5, 11.5], pose: [-100.17, -70.48, 27], mass: 0.68, category: free}
  - {name: cube_069, shape: box, size: [10, 10, 10], pose: [124.18, 134.41, 80], mass: 0.4, category: constrained, axis: x, axis_frame: world}
  - {name: cube_070, shape: box, size: [10.1, 10.1, 10.1], pose: [-12.34, 56.56, 1], mass: 0.66, category: free}
  - {name: cube_071, shape: box, size: [11, 11, 11], pose: [-135.75, -9.11, 34], mass: 0.52, category: constrained, axis: x, axis_frame: world}
  - {name: cube_072, shape: box, size: [13.5, 13.5, 13.5], pose: [136.37, 122.09, 20], mass: 0.75, category: free}
  - {name: cube_073, shape: box, size: [13, 13, 13], pose: [121.1, 73.54, 88], mass: 0.35, category: free}
  - {name: cube_074, shape: box, size: [10.8, 10.8, 10.8], pose: [-92.95, -125.98, 59], category: fixed}
  - {name: cube_075, shape: box, size: [9.5, 9.5, 9.5], pose: [-104.07, 6.55, 48], mass: 0.95, category: free}
  - {name: cube_076, shape: box, size: [10.7, 10.7, 10.7], pose: [-61.68, -88.51, 24], mass: 0.78, category: free}
  - {name: cube_077, shape: box, size: [11.7, 11.7, 11.7], pose: [-110.19, 49.62, 75], mass: 0.26, category: free}
  - {name: cube_078, shape: box, size: [8.8, 8.8, 8.8], pose: [-65.84, 30.97, 45], mass: 0.6, category: free}
  - {name: cube_079, shape: box, size: [10.7, 10.7, 10.7], pose: [90.76, -53.07, 29], mass: 0.4, category: free}
  - {name: cube_080, shape: box, size: [12.9, 12.9, 12.9], pose: [34.49, 32.14, 59], mass: 0.41, category: free}
  - {name: cube_081, shape: box, size: [9.5, 9.5, 9.5], pose: [54.06, 125.36, 70], mass: 0.88, category: constrained, axis: y, axis_frame: world}
  - {name: cube_082, shape: box, size: [10.8, 10.8, 10.8], pose: [39.43, -73.92, 67], mass: 0.43, category: free}
  - {name: cube_083, shape: box, size: [10.3, 10.3, 10.3], pose: [139.64, -3.73, 40], mass: 0.62, category: constrained, axis: x, axis_frame: world}
  - {name: cube_084, shape: box, size: [9.7, 9.7, 9.7], pose: [22.38, -65.25, 43], category: fixed}
  - {name: cube_085, shape: box, size: [11.2, 11.2, 11.2], pose: [62.9, 135, 62], category: fixed}
  - {name: cube_086, shape: box, size: [9.3, 9.3, 9.3], pose: [-41.93, -71.86, 17], category: fixed}
  - {name: cube_087, shape: box, size: [9.8, 9.8, 9.8], pose: [33.7, -123.51, 79], mass: 0.47, category: free}
  - {name: cube_088, shape: box, size: [11.4, 11.4, 11.4], pose: [120.78, 116.53, 41], mass: 0.66, category: constrained, axis: x, axis_frame: world}
  - {name: cube_089, shape: box, size: [9.4, 9.4, 9.4], pose: [46.75, 9.68, 32], mass: 0.21, category: free}
  - {name: cube_090, shape: box, size: [9.1, 9.1, 9.1], pose: [97.27, 30.5, 83], category: fixed}
  - {name: cube_091, shape: box, size: [10.8, 10.8, 10.8], pose: [100.61, 3.04, 84], mass: 0.97, category: free}
  - {name: cube_092, shape: box, size: [10.6, 10.6, 10.6], pose: [57.31, 84.91, 60], mass: 0.4, category: free}
  - {name: cube_093, shape: box, size: [9.5, 9.5, 9.5], pose: [100.89, -137.1, 55], mass: 0.42, category: free}
  - {name: cube_094, shape: box, size: [9.2, 9.2, 9.2], pose: [-87.91, -103.78, 18], mass: 0.88, category: constrained, axis: x, axis_frame: world}
  - {name: cube_095, shape: box, size: [8.1, 8.1, 8.1], pose: [-111.73, -122.5, 82], category: fixed}
  - {name: cube_096, shape: box, size: [9.3, 9.3, 9.3], pose: [-139.37, 63.53, 36], mass: 0.72, category: free}
  - {name: cube_097, shape: box, size: [10.9, 10.9, 10.9], pose: [-9.86, -62.88, 16], mass: 0.82, category: free}
  - {name: cube_098, shape: box, size: [9.6, 9.6, 9.6], pose: [-133.23, 97.68, 48], mass: 0.66, category: free}
  - {name: cube_099, shape: box, size: [13.9, 13.9, 13.9], pose: [22.23, -90.08, 47], mass: 0.89, category: free}
  - {name: cube_100, shape: box, size: [9.3, 9.3, 9.3], pose: [-23.85, 78.79, 90], category: fixed}

state_bounds:
  x: [-150, 150]
  y: [-150, 150]
  z: [-5, 40]
  linear_velocity: [-20, 20]
  angular_velocity: [-20, 20]

planning:
  control_bounds: [-10, 10]
  propagation_step: 0.07
  control_steps: [10, 50]
  goal_bias: 0.05
