# Made by: physplan-scene generate --name lane-20 --room 300,300 --cubes 20 --cube-size 8,14 --cube-mass 0.2,1 --fixed-share 0.1 --constrained-share 0.2 --walls 2 --robot-radius 10 --start -120,120 --goal 120,-120 --gap 1 --lane 30 --seed 1
# free path with nothing moved: yes (flood fill, 1-unit cells)
# Random cubes in a walled room, placed without overlap (physplan/physics/scene_generator.hpp);
# the free-path line above is the flood fill's answer (physplan/physics/free_path.hpp).
length_unit: mm
description: "lane-20: 20 cubes (14 free, 4 constrained, 2 fixed), 2 walls, a lane 30 wide kept clear from start to goal, seed 1"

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
  - {name: cube_01, shape: box, size: [12.7, 12.7, 12.7], pose: [-24.4, -75.07, 20], mass: 0.43, category: free}
  - {name: cube_02, shape: box, size: [12.8, 12.8, 12.8], pose: [-69.02, -64.19, 43], mass: 0.8, category: free}
  - {name: cube_03, shape: box, size: [10.7, 10.7, 10.7], pose: [-53.47, -116.05, 28], mass: 0.3, category: free}
  - {name: cube_04, shape: box, size: [8.4, 8.4, 8.4], pose: [44.34, 87.06, 63], mass: 0.51, category: free}
  - {name: cube_05, shape: box, size: [11.2, 11.2, 11.2], pose: [-92.89, 29.1, 36], mass: 0.91, category: constrained, axis: x, axis_frame: world}
  - {name: cube_06, shape: box, size: [10.2, 10.2, 10.2], pose: [-65.02, 115.59, 3], mass: 0.41, category: free}
  - {name: cube_07, shape: box, size: [12.8, 12.8, 12.8], pose: [15.24, 68.65, 44], category: fixed}
  - {name: cube_08, shape: box, size: [10.7, 10.7, 10.7], pose: [-132.98, -92.43, 16], mass: 0.21, category: free}
  - {name: cube_09, shape: box, size: [8.5, 8.5, 8.5], pose: [-109.75, -80.69, 0], mass: 0.93, category: free}
  - {name: cube_10, shape: box, size: [10.9, 10.9, 10.9], pose: [138.43, 48.29, 22], mass: 0.63, category: constrained, axis: x, axis_frame: world}
  - {name: cube_11, shape: box, size: [11.6, 11.6, 11.6], pose: [56.45, 66.23, 51], mass: 0.57, category: free}
  - {name: cube_12, shape: box, size: [11.8, 11.8, 11.8], pose: [119.07, 51.94, 70], mass: 0.49, category: constrained, axis: x, axis_frame: world}
  - {name: cube_13, shape: box, size: [8.1, 8.1, 8.1], pose: [-1.68, 68.61, 13], mass: 0.82, category: free}
  - {name: cube_14, shape: box, size: [9.6, 9.6, 9.6], pose: [81.96, -7.85, 13], mass: 0.97, category: free}
  - {name: cube_15, shape: box, size: [13.4, 13.4, 13.4], pose: [41.75, 113.89, 61], mass: 0.81, category: free}
  - {name: cube_16, shape: box, size: [8.3, 8.3, 8.3], pose: [-69.49, 136.26, 78], mass: 0.26, category: free}
  - {name: cube_17, shape: box, size: [9.7, 9.7, 9.7], pose: [65.38, 44.5, 37], mass: 0.67, category: free}
  - {name: cube_18, shape: box, size: [10.1, 10.1, 10.1], pose: [49.55, 49.31, 45], mass: 0.45, category: constrained, axis: x, axis_frame: world}
  - {name: cube_19, shape: box, size: [9.3, 9.3, 9.3], pose: [72.04, -104.46, 72], mass: 0.83, category: free}
  - {name: cube_20, shape: box, size: [10.5, 10.5, 10.5], pose: [93.05, 106.83, 11], category: fixed}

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
