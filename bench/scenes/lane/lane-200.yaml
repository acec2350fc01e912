# Made by: physplan-scene generate --name lane-200 --room 300,300 --cubes 200 --cube-size 8,14 --cube-mass 0.2,1 --fixed-share 0.1 --constrained-share 0.2 --walls 2 --robot-radius 10 --start -120,120 --goal 120,-120 --gap 1 --lane 30 --seed 1
# free path with nothing moved: yes (flood fill, 1-unit cells)
# Random cubes in a walled room, placed without overlap (physplan/physics/scene_generator.hpp);
# the free-path line above is the flood fill's answer (physplan/physics/free_path.hpp).
length_unit: mm
description: "lane-200: 200 cubes (140 free, 40 constrained, 20 fixed), 2 walls, a lane 30 wide kept clear from start to goal, seed 1"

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
  - {name: cube_002, shape: box, size: [12.8, 12.8, 12.8], pose: [-69.02, -64.19, 43], mass: 0.8, category: free}
  - {name: cube_003, shape: box, size: [10.7, 10.7, 10.7], pose: [-53.47, -116.05, 28], mass: 0.3, category: constrained, axis: y, axis_frame: world}
  - {name: cube_004, shape: box, size: [8.4, 8.4, 8.4], pose: [44.34, 87.06, 63], mass: 0.51, category: constrained, axis: x, axis_frame: world}
  - {name: cube_005, shape: box, size: [11.2, 11.2, 11.2], pose: [-92.89, 29.1, 36], mass: 0.91, category: constrained, axis: x, axis_frame: world}
  - {name: cube_006, shape: box, size: [10.2, 10.2, 10.2], pose: [-65.02, 115.59, 3], mass: 0.41, category: free}
  - {name: cube_007, shape: box, size: [12.8, 12.8, 12.8], pose: [15.24, 68.65, 44], mass: 0.21, category: free}
  - {name: cube_008, shape: box, size: [10.7, 10.7, 10.7], pose: [-132.98, -92.43, 16], category: fixed}
  - {name: cube_009, shape: box, size: [8.5, 8.5, 8.5], pose: [-109.75, -80.69, 0], mass: 0.93, category: free}
  - {name: cube_010, shape: box, size: [10.9, 10.9, 10.9], pose: [138.43, 48.29, 22], mass: 0.63, category: free}
  - {name: cube_011, shape: box, size: [11.6, 11.6, 11.6], pose: [56.45, 66.23, 51], mass: 0.57, category: free}
  - {name: cube_012, shape: box, size: [11.8, 11.8, 11.8], pose: [119.07, 51.94, 70], mass: 0.49, category: free}
  - {name: cube_013, shape: box, size: [8.1, 8.1, 8.1], pose: [-1.68, 68.61, 13], category: fixed}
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
  - {name: cube_024, shape: box, size: [11.5, 11.5, 11.5], pose: [-87.29, -86.87, 44], category: fixed}
  - {name: cube_025, shape: box, size: [13.2, 13.2, 13.2], pose: [-68.34, -14.26, 82], mass: 0.65, category: free}
  - {name: cube_026, shape: box, size: [12.5, 12.5, 12.5], pose: [61.57, -124.61, 9], mass: 0.25, category: free}
  - {name: cube_027, shape: box, size: [9.1, 9.1, 9.1], pose: [27.18, 117.37, 75], mass: 0.96, category: free}
  - {name: cube_028, shape: box, size: [10.8, 10.8, 10.8], pose: [-107.11, 25.19, 40], mass: 0.73, category: free}
  - {name: cube_029, shape: box, size: [10.6, 10.6, 10.6], pose: [9.55, -71.75, 43], mass: 0.92, category: free}
  - {name: cube_030, shape: box, size: [11.9, 11.9, 11.9], pose: [22.71, 92.11, 6], mass: 0.93, category: free}
  - {name: cube_031, shape: box, size: [9.3, 9.3, 9.3], pose: [112.33, 95.77, 74], mass: 0.3, category: free}
  - {name: cube_032, shape: box, size: [8.6, 8.6, 8.6], pose: [-6.15, -89.74, 83], mass: 0.5, category: free}
  - {name: cube_033, shape: box, size: [11, 11, 11], pose: [84.78, 129.7, 18], mass: 0.47, category: constrained, axis: y, axis_frame: world}
  - {name: cube_034, shape: box, size: [11.7, 11.7, 11.7], pose: [91.44, 49.42, 89], mass: 0.92, category: free}
  - {name: cube_035, shape: box, size: [12.4, 12.4, 12.4], pose: [-19.15, -27.72, 42], mass: 0.96, category: constrained, axis: x, axis_frame: world}
  - {name: cube_036, shape: box, size: [13.3, 13.3, 13.3], pose: [77.49, 73.51, 32], mass: 0.6, category: free}
  - {name: cube_037, shape: box, size: [11.2, 11.2, 11.2], pose: [-31.06, -46.75, 47], mass: 0.31, category: free}
  - {name: cube_038, shape: box, size: [12.3, 12.3, 12.3], pose: [132.23, -71.44, 39], mass: 0.6, category: constrained, axis: y, axis_frame: world}
  - {name: cube_039, shape: box, size: [8.9, 8.9, 8.9], pose: [59.16, -1.09, 63], mass: 0.42, category: free}
  - {name: cube_040, shape: box, size: [13.8, 13.8, 13.8], pose: [118.84, -19.92, 43], mass: 0.72, category: free}
  - {name: cube_041, shape: box, size: [10, 10, 10], pose: [-10.02, 82.29, 48], mass: 0.82, category: constrained, axis: y, axis_frame: world}
  - {name: cube_042, shape: box, size: [12.2, 12.2, 12.2], pose: [64.01, 14.84, 62], mass: 0.9, category: free}
  - {name: cube_043, shape: box, size: [10.1, 10.1, 10.1], pose: [34.22, 137.89, 48], mass: 0.54, category: constrained, axis: y, axis_frame: world}
  - {name: cube_044, shape: box, size: [12.6, 12.6, 12.6], pose: [-31.17, -118.1, 62], mass: 0.99, category: free}
  - {name: cube_045, shape: box, size: [11.6, 11.6, 11.6], pose: [-12.85, 104.18, 75], mass: 0.23, category: free}
  - {name: cube_046, shape: box, size: [8.2, 8.2, 8.2], pose: [46.66, -133.52, 57], mass: 0.45, category: free}
  - {name: cube_047, shape: box, size: [11.1, 11.1, 11.1], pose: [87.26, 11.34, 27], mass: 0.44, category: free}
  - {name: cube_048, shape: box, size: [9.3, 9.3, 9.3], pose: [55.56, -13.47, 69], mass: 0.37, category: free}
  - {name: cube_049, shape: box, size: [13.7, 13.7, 13.7], pose: [-106.49, -108.14, 48], mass: 0.32, category: free}
  - {name: cube_050, shape: box, size: [11.6, 11.6, 11.6], pose: [30.3, 51.21, 50], mass: 0.37, category: free}
  - {name: cube_051, shape: box, size: [11.8, 11.8, 11.8], pose: [3.9, 139.58, 83], mass: 0.71, category: free}
  - {name: cube_052, shape: box, size: [11.4, 11.4, 11.4], pose: [-112.05, 76.94, 10], mass: 0.77, category: free}
  - {name: cube_053, shape: box, size: [12.9, 12.9, 12.9], pose: [17.65, -110.49, 69], mass: 0.97, category: free}
  - {name: cube_054, shape: box, size: [11.6, 11.6, 11.6], pose: [-85.18, 53.24, 45], mass: 0.96, category: free}
  - {name: cube_055, shape: box, size: [8.9, 8.9, 8.9], pose: [-82.06, -37.6, 87], category: fixed}
  - {name: cube_056, shape: box, size: [11.6, 11.6, 11.6], pose: [-25.89, 119.86, 1], mass: 0.34, category: free}
  - {name: cube_057, shape: box, size: [10, 10, 10], pose: [-32.48, -133.73, 87], mass: 0.28, category: free}
  - {name: cube_058, shape: box, size: [12.5, 12.5, 12.5], pose: [-52.68, -42.76, 59], mass: 0.4, category: free}
  - {name: cube_059, shape: box, size: [8.3, 8.3, 8.3], pose: [115.86, 9.06, 22], mass: 0.73, category: free}
  - {name: cube_060, shape: box, size: [9.9, 9.9, 9.9], pose: [-41.23, -104.52, 87], mass: 1, category: free}
  - {name: cube_061, shape: box, size: [9.3, 9.3, 9.3], pose: [118.7, -86.21, 68], mass: 0.5, category: free}
  - {name: cube_062, shape: box, size: [9.4, 9.4, 9.4], pose: [107.12, 79.34, 44], category: fixed}
  - {name: cube_063, shape: box, size: [13.5, 13.5, 13.5], pose: [138.72, -88.24, 17], mass: 0.32, category: free}
  - {name: cube_064, shape: box, size: [13, 13, 13], pose: [110.21, -44.39, 22], mass: 0.65, category: free}
  - {name: cube_065, shape: box, size: [9.1, 9.1, 9.1], pose: [-131.83, -109.97, 67], mass: 0.56, category: free}
  - {name: cube_066, shape: box, size: [9.3, 9.3, 9.3], pose: [109.76, 27.14, 68], mass: 0.89, category: free}
  - {name: cube_067, shape: box, size: [8.5, 8.5, 8.5], pose: [35.09, -110.52, 49], mass: 0.3, category: free}
  - {name: cube_068, shape: box, size: [11.5, 11.5, 11.5], pose: [-100.17, -70.48, 27], category: fixed}
  - {name: cube_069, shape: box, size: [10, 10, 10], pose: [124.18, 134.41, 80], mass: 0.4, category: free}
  - {name: cube_070, shape: box, size: [10.1, 10.1, 10.1], pose: [-12.34, 56.56, 1], mass: 0.66, category: constrained, axis: y, axis_frame: world}
  - {name: cube_071, shape: box, size: [11, 11, 11], pose: [-135.75, -9.11, 34], mass: 0.52, category: free}
  - {name: cube_072, shape: box, size: [13.5, 13.5, 13.5], pose: [136.37, 122.09, 20], mass: 0.75, category: free}
  - {name: cube_073, shape: box, size: [13, 13, 13], pose: [121.1, 73.54, 88], mass: 0.35, category: free}
  - {name: cube_074, shape: box, size: [10.8, 10.8, 10.8], pose: [-92.95, -125.98, 59], mass: 0.27, category: free}
  - {name: cube_075, shape: box, size: [9.5, 9.5, 9.5], pose: [-104.07, 6.55, 48], mass: 0.95, category: free}
  - {name: cube_076, shape: box, size: [10.7, 10.7, 10.7], pose: [-61.68, -88.51, 24], mass: 0.78, category: free}
  - {name: cube_077, shape: box, size: [11.7, 11.7, 11.7], pose: [-110.19, 49.62, 75], mass: 0.26, category: free}
  - {name: cube_078, shape: box, size: [8.8, 8.8, 8.8], pose: [-65.84, 30.97, 45], category: fixed}
  - {name: cube_079, shape: box, size: [10.7, 10.7, 10.7], pose: [90.76, -53.07, 29], mass: 0.4, category: free}
  - {name: cube_080, shape: box, size: [12.9, 12.9, 12.9], pose: [34.49, 32.14, 59], mass: 0.41, category: constrained, axis: x, axis_frame: world}
  - {name: cube_081, shape: box, size: [9.5, 9.5, 9.5], pose: [54.06, 125.36, 70], category: fixed}
  - {name: cube_082, shape: box, size: [10.8, 10.8, 10.8], pose: [39.43, -73.92, 67], category: fixed}
  - {name: cube_083, shape: box, size: [10.3, 10.3, 10.3], pose: [139.64, -3.73, 40], mass: 0.62, category: free}
  - {name: cube_084, shape: box, size: [9.7, 9.7, 9.7], pose: [22.38, -65.25, 43], mass: 0.3, category: free}
  - {name: cube_085, shape: box, size: [11.2, 11.2, 11.2], pose: [62.9, 135, 62], mass: 0.89, category: free}
  - {name: cube_086, shape: box, size: [9.3, 9.3, 9.3], pose: [-41.93, -71.86, 17], mass: 0.75, category: free}
  - {name: cube_087, shape: box, size: [9.8, 9.8, 9.8], pose: [33.7, -123.51, 79], mass: 0.47, category: constrained, axis: x, axis_frame: world}
  - {name: cube_088, shape: box, size: [11.4, 11.4, 11.4], pose: [120.78, 116.53, 41], mass: 0.66, category: free}
  - {name: cube_089, shape: box, size: [9.4, 9.4, 9.4], pose: [46.75, 9.68, 32], mass: 0.21, category: free}
  - {name: cube_090, shape: box, size: [9.1, 9.1, 9.1], pose: [97.27, 30.5, 83], mass: 0.22, category: constrained, axis: x, axis_frame: world}
  - {name: cube_091, shape: box, size: [10.8, 10.8, 10.8], pose: [100.61, 3.04, 84], mass: 0.97, category: free}
  - {name: cube_092, shape: box, size: [10.6, 10.6, 10.6], pose: [57.31, 84.91, 60], mass: 0.4, category: free}
  - {name: cube_093, shape: box, size: [9.5, 9.5, 9.5], pose: [100.89, -137.1, 55], mass: 0.42, category: free}
  - {name: cube_094, shape: box, size: [9.2, 9.2, 9.2], pose: [-87.91, -103.78, 18], mass: 0.88, category: free}
  - {name: cube_095, shape: box, size: [8.1, 8.1, 8.1], pose: [-111.73, -122.5, 82], mass: 0.95, category: free}
  - {name: cube_096, shape: box, size: [9.3, 9.3, 9.3], pose: [-139.37, 63.53, 36], mass: 0.72, category: free}
  - {name: cube_097, shape: box, size: [10.9, 10.9, 10.9], pose: [-9.86, -62.88, 16], mass: 0.82, category: constrained, axis: x, axis_frame: world}
  - {name: cube_098, shape: box, size: [9.6, 9.6, 9.6], pose: [-133.23, 97.68, 48], mass: 0.66, category: free}
  - {name: cube_099, shape: box, size: [13.9, 13.9, 13.9], pose: [22.23, -90.08, 47], mass: 0.89, category: constrained, axis: y, axis_frame: world}
  - {name: cube_100, shape: box, size: [9.3, 9.3, 9.3], pose: [-23.85, 78.79, 90], mass: 0.43, category: free}
  - {name: cube_101, shape: box, size: [8.6, 8.6, 8.6], pose: [-68.42, -45.43, 59], mass: 0.42, category: constrained, axis: x, axis_frame: world}
  - {name: cube_102, shape: box, size: [9.5, 9.5, 9.5], pose: [-98.11, -94.16, 42], category: fixed}
  - {name: cube_103, shape: box, size: [10.4, 10.4, 10.4], pose: [-16.22, -112.5, 89], mass: 0.46, category: free}
  - {name: cube_104, shape: box, size: [8.6, 8.6, 8.6], pose: [-139.45, -122.01, 5], mass: 0.56, category: constrained, axis: y, axis_frame: world}
  - {name: cube_105, shape: box, size: [9.3, 9.3, 9.3], pose: [-26.33, -14.65, 22], mass: 0.95, category: free}
  - {name: cube_106, shape: box, size: [10.3, 10.3, 10.3], pose: [64.52, -28.87, 2], mass: 0.45, category: constrained, axis: x, axis_frame: world}
  - {name: cube_107, shape: box, size: [11.7, 11.7, 11.7], pose: [-117.22, -43.13, 1], mass: 0.88, category: free}
  - {name: cube_108, shape: box, size: [8.5, 8.5, 8.5], pose: [125.38, 102.19, 78], mass: 0.26, category: free}
  - {name: cube_109, shape: box, size: [10.9, 10.9, 10.9], pose: [100.41, 140.56, 77], mass: 0.86, category: free}
  - {name: cube_110, shape: box, size: [8, 8, 8], pose: [-81.54, 119.87, 78], mass: 0.44, category: free}
  - {name: cube_111, shape: box, size: [9.2, 9.2, 9.2], pose: [-58.39, -102.03, 28], mass: 0.7, category: constrained, axis: x, axis_frame: world}
  - {name: cube_112, shape: box, size: [9.2, 9.2, 9.2], pose: [-64, 95.9, 58], category: fixed}
  - {name: cube_113, shape: box, size: [11, 11, 11], pose: [2.41, -127.58, 84], category: fixed}
  - {name: cube_114, shape: box, size: [12.5, 12.5, 12.5], pose: [132.9, -49.64, 54], mass: 0.36, category: constrained, axis: y, axis_frame: world}
  - {name: cube_115, shape: box, size: [12.1, 12.1, 12.1], pose: [-137.17, 15.12, 22], mass: 0.9, category: free}
  - {name: cube_116, shape: box, size: [9.6, 9.6, 9.6], pose: [-67.02, -140.26, 21], mass: 0.36, category: free}
  - {name: cube_117, shape: box, size: [8.3, 8.3, 8.3], pose: [37.62, -94.58, 13], mass: 0.67, category: constrained, axis: y, axis_frame: world}
  - {name: cube_118, shape: box, size: [12.8, 12.8, 12.8], pose: [95.12, 69.32, 48], mass: 0.94, category: free}
  - {name: cube_119, shape: box, size: [9.4, 9.4, 9.4], pose: [-41.22, -90.28, 87], mass: 0.51, category: constrained, axis: x, axis_frame: world}
  - {name: cube_120, shape: box, size: [9.8, 9.8, 9.8], pose: [-70.65, 7.01, 1], mass: 0.6, category: constrained, axis: x, axis_frame: world}
  - {name: cube_121, shape: box, size: [13.1, 13.1, 13.1], pose: [139.23, -135.54, 70], mass: 0.75, category: constrained, axis: x, axis_frame: world}
  - {name: cube_122, shape: box, size: [13, 13, 13], pose: [-13.13, -45.36, 55], mass: 0.83, category: free}
  - {name: cube_123, shape: box, size: [11.4, 11.4, 11.4], pose: [75.46, 36, 52], mass: 0.51, category: constrained, axis: y, axis_frame: world}
  - {name: cube_124, shape: box, size: [9.8, 9.8, 9.8], pose: [-119.16, -70.27, 73], mass: 0.57, category: constrained, axis: y, axis_frame: world}
  - {name: cube_125, shape: box, size: [13.9, 13.9, 13.9], pose: [-76.73, -114.08, 23], mass: 0.97, category: free}
  - {name: cube_126, shape: box, size: [9.9, 9.9, 9.9], pose: [131.73, 24.45, 36], mass: 0.42, category: free}
  - {name: cube_127, shape: box, size: [12.7, 12.7, 12.7], pose: [-35.62, 91.02, 56], mass: 0.85, category: free}
  - {name: cube_128, shape: box, size: [8.3, 8.3, 8.3], pose: [15.16, -52.68, 46], mass: 0.42, category: free}
  - {name: cube_129, shape: box, size: [10.1, 10.1, 10.1], pose: [-87.49, -63.56, 15], mass: 0.62, category: free}
  - {name: cube_130, shape: box, size: [11.1, 11.1, 11.1], pose: [47.08, -102.74, 43], mass: 0.36, category: free}
  - {name: cube_131, shape: box, size: [9.4, 9.4, 9.4], pose: [138.82, -21.97, 61], mass: 0.23, category: free}
  - {name: cube_132, shape: box, size: [8.6, 8.6, 8.6], pose: [-48.25, 81.53, 29], mass: 0.38, category: constrained, axis: y, axis_frame: world}
  - {name: cube_133, shape: box, size: [9.8, 9.8, 9.8], pose: [-137.54, -51.97, 46], mass: 0.89, category: free}
  - {name: cube_134, shape: box, size: [11.4, 11.4, 11.4], pose: [-18.49, 133.47, 82], mass: 0.79, category: constrained, axis: x, axis_frame: world}
  - {name: cube_135, shape: box, size: [8.8, 8.8, 8.8], pose: [14.94, 40.25, 9], mass: 0.41, category: free}
  - {name: cube_136, shape: box, size: [9.1, 9.1, 9.1], pose: [140.86, 75.38, 6], mass: 0.2, category: constrained, axis: y, axis_frame: world}
  - {name: cube_137, shape: box, size: [9.7, 9.7, 9.7], pose: [-100.12, 137.59, 72], mass: 0.24, category: free}
  - {name: cube_138, shape: box, size: [10.4, 10.4, 10.4], pose: [-133.94, 36.79, 13], category: fixed}
  - {name: cube_139, shape: box, size: [8.1, 8.1, 8.1], pose: [-44.92, 138.85, 38], mass: 0.56, category: free}
  - {name: cube_140, shape: box, size: [10.7, 10.7, 10.7], pose: [-26.87, -94.02, 14], mass: 0.89, category: free}
  - {name: cube_141, shape: box, size: [11.3, 11.3, 11.3], pose: [28.29, 8.59, 63], mass: 0.92, category: free}
  - {name: cube_142, shape: box, size: [8.5, 8.5, 8.5], pose: [-128.89, 72.19, 67], mass: 0.92, category: free}
  - {name: cube_143, shape: box, size: [11.3, 11.3, 11.3], pose: [-103.5, -22.4, 77], mass: 0.63, category: constrained, axis: x, axis_frame: world}
  - {name: cube_144, shape: box, size: [8.5, 8.5, 8.5], pose: [-104.25, 60.96, 53], mass: 0.51, category: free}
  - {name: cube_145, shape: box, size: [11.4, 11.4, 11.4], pose: [15.82, -131.33, 83], mass: 0.71, category: constrained, axis: y, axis_frame: world}
  - {name: cube_146, shape: box, size: [10.8, 10.8, 10.8], pose: [-74.47, -129.87, 41], mass: 0.65, category: free}
  - {name: cube_147, shape: box, size: [10.3, 10.3, 10.3], pose: [-1.01, -108.72, 25], mass: 0.94, category: free}
  - {name: cube_148, shape: box, size: [8.1, 8.1, 8.1], pose: [100.51, 90.05, 85], mass: 0.55, category: constrained, axis: x, axis_frame: world}
  - {name: cube_149, shape: box, size: [8.6, 8.6, 8.6], pose: [-132.25, -62.81, 38], mass: 0.81, category: constrained, axis: y, axis_frame: world}
  - {name: cube_150, shape: box, size: [8.1, 8.1, 8.1], pose: [136.74, -103.38, 54], category: fixed}
  - {name: cube_151, shape: box, size: [9.1, 9.1, 9.1], pose: [-122.51, -117.61, 80], mass: 0.25, category: free}
  - {name: cube_152, shape: box, size: [8.8, 8.8, 8.8], pose: [-108.36, -59.87, 25], mass: 0.36, category: free}
  - {name: cube_153, shape: box, size: [8.7, 8.7, 8.7], pose: [100.76, -69.05, 35], mass: 0.25, category: free}
  - {name: cube_154, shape: box, size: [8.1, 8.1, 8.1], pose: [81.58, -130.37, 53], mass: 0.36, category: free}
  - {name: cube_155, shape: box, size: [9.6, 9.6, 9.6], pose: [-1.44, -79.57, 87], mass: 0.88, category: free}
  - {name: cube_156, shape: box, size: [8, 8, 8], pose: [-141.89, -32.79, 77], mass: 0.7, category: free}
  - {name: cube_157, shape: box, size: [9.1, 9.1, 9.1], pose: [-47.72, 105.06, 38], mass: 0.33, category: constrained, axis: x, axis_frame: world}
  - {name: cube_158, shape: box, size: [8.8, 8.8, 8.8], pose: [-97.42, -138.79, 50], mass: 0.99, category: free}
  - {name: cube_159, shape: box, size: [9.2, 9.2, 9.2], pose: [101.99, -29.47, 57], mass: 0.79, category: free}
  - {name: cube_160, shape: box, size: [9, 9, 9], pose: [73.3, 102.17, 68], mass: 0.76, category: free}
  - {name: cube_161, shape: box, size: [8.2, 8.2, 8.2], pose: [3.02, 103.2, 60], mass: 0.25, category: constrained, axis: x, axis_frame: world}
  - {name: cube_162, shape: box, size: [10.1, 10.1, 10.1], pose: [-54.74, -25.37, 42], mass: 0.75, category: free}
  - {name: cube_163, shape: box, size: [10, 10, 10], pose: [-136.81, -139.43, 70], mass: 0.52, category: constrained, axis: y, axis_frame: world}
  - {name: cube_164, shape: box, size: [8.2, 8.2, 8.2], pose: [99.03, 120.22, 87], mass: 0.72, category: free}
  - {name: cube_165, shape: box, size: [10.2, 10.2, 10.2], pose: [-119.89, -90.17, 20], mass: 0.33, category: free}
  - {name: cube_166, shape: box, size: [9, 9, 9], pose: [-96.44, 46.56, 46], mass: 0.75, category: free}
  - {name: cube_167, shape: box, size: [10.8, 10.8, 10.8], pose: [-110.31, -137.09, 83], category: fixed}
  - {name: cube_168, shape: box, size: [8.2, 8.2, 8.2], pose: [5.98, -45.56, 27], mass: 0.41, category: free}
  - {name: cube_169, shape: box, size: [13.4, 13.4, 13.4], pose: [-47.24, -9.74, 89], category: fixed}
  - {name: cube_170, shape: box, size: [10.2, 10.2, 10.2], pose: [-138.25, -79.17, 26], mass: 0.92, category: free}
  - {name: cube_171, shape: box, size: [13.9, 13.9, 13.9], pose: [14.41, 119.62, 80], mass: 0.76, category: free}
  - {name: cube_172, shape: box, size: [12.7, 12.7, 12.7], pose: [-49, 124.39, 39], mass: 0.48, category: free}
  - {name: cube_173, shape: box, size: [9.9, 9.9, 9.9], pose: [-81.78, -2.65, 56], mass: 0.82, category: free}
  - {name: cube_174, shape: box, size: [12.3, 12.3, 12.3], pose: [30.13, -141.3, 88], mass: 0.84, category: free}
  - {name: cube_175, shape: box, size: [9.3, 9.3, 9.3], pose: [134.95, 97.63, 70], mass: 0.8, category: free}
  - {name: cube_176, shape: box, size: [8.7, 8.7, 8.7], pose: [-56.18, -135.56, 48], mass: 0.31, category: free}
  - {name: cube_177, shape: box, size: [9.8, 9.8, 9.8], pose: [53.38, 26.81, 12], category: fixed}
  - {name: cube_178, shape: box, size: [8.1, 8.1, 8.1], pose: [-76.64, -95.65, 16], mass: 0.9, category: free}
  - {name: cube_179, shape: box, size: [10.9, 10.9, 10.9], pose: [106.78, -11.82, 47], mass: 0.89, category: free}
  - {name: cube_180, shape: box, size: [9.6, 9.6, 9.6], pose: [-79.83, 35.43, 50], mass: 0.94, category: free}
  - {name: cube_181, shape: box, size: [8.1, 8.1, 8.1], pose: [15.66, 27.42, 36], mass: 0.33, category: free}
  - {name: cube_182, shape: box, size: [10.5, 10.5, 10.5], pose: [77.29, -42.74, 87], mass: 0.65, category: free}
  - {name: cube_183, shape: box, size: [9.9, 9.9, 9.9], pose: [-2.92, 34.98, 20], mass: 0.66, category: free}
  - {name: cube_184, shape: box, size: [9.7, 9.7, 9.7], pose: [-18.59, 91.45, 72], mass: 0.36, category: constrained, axis: y, axis_frame: world}
  - {name: cube_185, shape: box, size: [8.3, 8.3, 8.3], pose: [125.41, -3.71, 1], mass: 0.7, category: constrained, axis: y, axis_frame: world}
  - {name: cube_186, shape: box, size: [10.5, 10.5, 10.5], pose: [-1.83, -33.36, 17], mass: 0.93, category: free}
  - {name: cube_187, shape: box, size: [8.1, 8.1, 8.1], pose: [86.35, -119.25, 58], mass: 0.47, category: constrained, axis: y, axis_frame: world}
  - {name: cube_188, shape: box, size: [13.1, 13.1, 13.1], pose: [18.85, 139.73, 3], mass: 0.21, category: free}
  - {name: cube_189, shape: box, size: [8.6, 8.6, 8.6], pose: [15.56, 15.09, 32], category: fixed}
  - {name: cube_190, shape: box, size: [9.5, 9.5, 9.5], pose: [82.42, -28.62, 1], mass: 0.27, category: constrained, axis: x, axis_frame: world}
  - {name: cube_191, shape: box, size: [8, 8, 8], pose: [108.27, 107.91, 23], mass: 0.53, category: constrained, axis: x, axis_frame: world}
  - {name: cube_192, shape: box, size: [8.1, 8.1, 8.1], pose: [-85.16, 133.02, 6], mass: 0.65, category: free}
  - {name: cube_193, shape: box, size: [9.3, 9.3, 9.3], pose: [-79.29, 21.29, 89], mass: 0.21, category: free}
  - {name: cube_194, shape: box, size: [10.8, 10.8, 10.8], pose: [-88.02, -21.89, 50], category: fixed}
  - {name: cube_195, shape: box, size: [8.5, 8.5, 8.5], pose: [-25.69, 67.11, 69], mass: 0.95, category: free}
  - {name: cube_196, shape: box, size: [9.8, 9.8, 9.8], pose: [-136, 85.04, 51], mass: 0.28, category: free}
  - {name: cube_197, shape: box, size: [9.3, 9.3, 9.3], pose: [-35.78, -26.08, 28], mass: 0.98, category: free}
  - {name: cube_198, shape: box, size: [9.9, 9.9, 9.9], pose: [-124.8, -140.59, 72], category: fixed}
  - {name: cube_199, shape: box, size: [8.7, 8.7, 8.7], pose: [73.26, 57.3, 63], mass: 0.48, category: free}
  - {name: cube_200, shape: box, size: [9.1, 9.1, 9.1], pose: [118.81, -61.23, 7], mass: 0.6, category: free}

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
