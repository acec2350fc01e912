# Made by: physplan-scene generate --name lane-50 --room 300,300 --cubes 50 --cube-size 8,14 --cube-mass 0.2,1 --fixed-share 0.1 --constrained-share 0.2 --walls 2 --robot-radius 10 --start -120,120 --goal 120,-120 --gap 1 --lane 30 --seed 1
# free path with nothing moved: yes (flood fill, 1-unit cells)
# Random cubes in a walled room, placed without overlap (physplan/physics/scene_generator.hpp);
# the free-path line above is the flood fill's answer (physplan/physics/free_path.hpp).
length_unit: mm
description: "lane-50: 50 cubes (35 free, 10 constrained, 5 fixed), 2 walls, a lane 30 wide kept clear from start to goal, seed 1"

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
  - {name: cube_01, shape: box, size: [12.7, 12.7, 12.7], pose: [-24.4, -75.07, 20], mass: 0.43, category: constrained, axis: y, axis_frame: world}
  - {name: cube_02, shape: box, size: [12.8, 12.8, 12.8], pose: [-69.02, -64.19, 43], mass: 0.8, category: constrained, axis: x, axis_frame: world}
  - {name: cube_03, shape: box, size: [10.7, 10.7, 10.7], pose: [-53.47, -116.05, 28], mass: 0.3, category: free}
  - {name: cube_04, shape: box, size: [8.4, 8.4, 8.4], pose: [44.34, 87.06, 63], mass: 0.51, category: free}
  - {name: cube_05, shape: box, size: [11.2, 11.2, 11.2], pose: [-92.89, 29.1, 36], mass: 0.91, category: free}
  - {name: cube_06, shape: box, size: [10.2, 10.2, 10.2], pose: [-65.02, 115.59, 3], category: fixed}
  - {name: cube_07, shape: box, size: [12.8, 12.8, 12.8], pose: [15.24, 68.65, 44], mass: 0.21, category: free}
  - {name: cube_08, shape: box, size: [10.7, 10.7, 10.7], pose: [-132.98, -92.43, 16], mass: 0.21, category: free}
  - {name: cube_09, shape: box, size: [8.5, 8.5, 8.5], pose: [-109.75, -80.69, 0], mass: 0.93, category: free}
  - {name: cube_10, shape: box, size: [10.9, 10.9, 10.9], pose: [138.43, 48.29, 22], mass: 0.63, category: free}
  - {name: cube_11, shape: box, size: [11.6, 11.6, 11.6], pose: [56.45, 66.23, 51], category: fixed}
  - {name: cube_12, shape: box, size: [11.8, 11.8, 11.8], pose: [119.07, 51.94, 70], mass: 0.49, category: free}
  - {name: cube_13, shape: box, size: [8.1, 8.1, 8.1], pose: [-1.68, 68.61, 13], mass: 0.82, category: free}
  - {name: cube_14, shape: box, size: [9.6, 9.6, 9.6], pose: [81.96, -7.85, 13], mass: 0.97, category: free}
  - {name: cube_15, shape: box, size: [13.4, 13.4, 13.4], pose: [41.75, 113.89, 61], mass: 0.81, category: free}
  - {name: cube_16, shape: box, size: [8.3, 8.3, 8.3], pose: [-69.49, 136.26, 78], mass: 0.26, category: constrained, axis: x, axis_frame: world}
  - {name: cube_17, shape: box, size: [9.7, 9.7, 9.7], pose: [65.38, 44.5, 37], mass: 0.67, category: free}
  - {name: cube_18, shape: box, size: [10.1, 10.1, 10.1], pose: [49.55, 49.31, 45], mass: 0.45, category: free}
  - {name: cube_19, shape: box, size: [9.3, 9.3, 9.3], pose: [72.04, -104.46, 72], mass: 0.83, category: free}
  - {name: cube_20, shape: box, size: [10.5, 10.5, 10.5], pose: [93.05, 106.83, 11], mass: 0.9, category: free}
  - {name: cube_21, shape: box, size: [10.4, 10.4, 10.4], pose: [-96.1, -10.57, 62], mass: 0.67, category: free}
  - {name: cube_22, shape: box, size: [13.6, 13.6, 13.6], pose: [-53.13, 8.57, 19], mass: 0.94, category: free}
  - {name: cube_23, shape: box, size: [10.7, 10.7, 10.7], pose: [-4.48, 122.41, 57], category: fixed}
  - {name: cube_24, shape: box, size: [11.5, 11.5, 11.5], pose: [-87.29, -86.87, 44], mass: 0.59, category: free}
  - {name: cube_25, shape: box, size: [13.2, 13.2, 13.2], pose: [-68.34, -14.26, 82], mass: 0.65, category: free}
  - {name: cube_26, shape: box, size: [12.5, 12.5, 12.5], pose: [61.57, -124.61, 9], mass: 0.25, category: free}
  - {name: cube_27, shape: box, size: [9.1, 9.1, 9.1], pose: [27.18, 117.37, 75], mass: 0.96, category: constrained, axis: y, axis_frame: world}
  - {name: cube_28, shape: box, size: [10.8, 10.8, 10.8], pose: [-107.11, 25.19, 40], category: fixed}
  - {name: cube_29, shape: box, size: [10.6, 10.6, 10.6], pose: [9.55, -71.75, 43], mass: 0.92, category: free}
  - {name: cube_30, shape: box, size: [11.9, 11.9, 11.9], pose: [22.71, 92.11, 6], mass: 0.93, category: constrained, axis: y, axis_frame: world}
  - {name: cube_31, shape: box, size: [9.3, 9.3, 9.3], pose: [112.33, 95.77, 74], category: fixed}
  - {name: cube_32, shape: box, size: [8.6, 8.6, 8.6], pose: [-6.15, -89.74, 83], mass: 0.5, category: free}
  - {name: cube_33, shape: box, size: [11, 11, 11], pose: [84.78, 129.7, 18], mass: 0.47, category: free}
  - {name: cube_34, shape: box, size: [11.7, 11.7, 11.7], pose: [91.44, 49.42, 89], mass: 0.92, category: free}
  - {name: cube_35, shape: box, size: [12.4, 12.4, 12.4], pose: [-19.15, -27.72, 42], mass: 0.96, category: constrained, axis: y, axis_frame: world}
  - {name: cube_36, shape: box, size: [13.3, 13.3, 13.3], pose: [77.49, 73.51, 32], mass: 0.6, category: free}
  - {name: cube_37, shape: box, size: [11.2, 11.2, 11.2], pose: [-31.06, -46.75, 47], mass: 0.31, category: free}
  - {name: cube_38, shape: box, size: [12.3, 12.3, 12.3], pose: [132.23, -71.44, 39], mass: 0.6, category: constrained, axis: y, axis_frame: world}
  - {name: cube_39, shape: box, size: [8.9, 8.9, 8.9], pose: [59.16, -1.09, 63], mass: 0.42, category: free}
  - {name: cube_40, shape: box, size: [13.8, 13.8, 13.8], pose: [118.84, -19.92, 43], mass: 0.72, category: constrained, axis: y, axis_frame: world}
  - {name: cube_41, shape: box, size: [10, 10, 10], pose: [-10.02, 82.29, 48], mass: 0.82, category: free}
  - {name: cube_42, shape: box, size: [12.2, 12.2, 12.2], pose: [64.01, 14.84, 62], mass: 0.9, category: free}
  - {name: cube_43, shape: box, size: [10.1, 10.1, 10.1], pose: [34.22, 137.89, 48], mass: 0.54, category: free}
  - {name: cube_44, shape: box, size: [12.6, 12.6, 12.6], pose: [-31.17, -118.1, 62], mass: 0.99, category: free}
  - {name: cube_45, shape: box, size: [11.6, 11.6, 11.6], pose: [-12.85, 104.18, 75], mass: 0.23, category: free}
  - {name: cube_46, shape: box, size: [8.2, 8.2, 8.2], pose: [46.66, -133.52, 57], mass: 0.45, category: free}
  - {name: cube_47, shape: box, size: [11.1, 11.1, 11.1], pose: [87.26, 11.34, 27], mass: 0.44, category: free}
  - {name: cube_48, shape: box, size: [9.3, 9.3, 9.3], pose: [55.56, -13.47, 69], mass: 0.37, category: constrained, axis: y, axis_frame: world}
  - {name: cube_49, shape: box, size: [13.7, 13.7, 13.7], pose: [-106.49, -108.14, 48], mass: 0.32, category: free}
  - {name: cube_50, shape: box, size: [11.6, 11.6, 11.6], pose: [30.3, 51.21, 50], mass: 0.37, category: constrained, axis: y, axis_frame: world}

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
