# Every shape and category, every optional section (a small variant of the paper scenes).
length_unit: mm
description: "all shapes"
world:
  gravity: [0, 0, -9.8]
  ode_step: 0.035
  solver: quick_step
  solver_iterations: 10
  erp: 0.5
  cfm: 0
  sleep_resting_bodies: false
  contact: {soft_erp: 0.5, soft_cfm: 1.0e-4, max_contacts_per_pair: 8}
  friction:
    default: 0.2
    pairs:
      - {between: [robot, floor], mu: 0.0}
      - {between: [wood, ice], mu: 0.05}
robot: {shape: sphere, radius: 8, mass: 2, start: [-100, -100], material: ice}
goal: {position: [100, 100], radius: 5}
bodies:
  - {name: wall, shape: box, size: [10, 100, 30], pose: [0, 0, 15], category: fixed}
  - {name: wedge, shape: triangular_prism, circumradius: 12, height: 20, pose: [50, -50, 30],
     mass: 0.3, category: free, material: wood}
  - name: plate
    shape: convex_polygon
    height: 5
    vertices: [[0, 0], [20, 0], [25, 10], [10, 20], [-5, 10]]
    pose: [-60, 60, -45]
    mass: 1.5
    category: constrained
    axis: y
    axis_frame: body
  - {name: ball, shape: sphere, radius: 6, pose: [60, 20, 0], mass: 0.2, category: free}
  - {name: slider, shape: box, size: [20, 20, 20], pose: [-40, -20, 0], mass: 0.5,
     category: constrained, axis: x, axis_frame: world}
  - {name: low, shape: box, size: [30, 30, 2], pose: [-100, -60, 0], category: fixed}
state_bounds:
  x: [-150, 150]
  y: [-150, 150]
  z: [-5, 40]
  linear_velocity: [-30, 30]
  angular_velocity: [-10, 10]
planning:
  control_bounds: [-5, 5]
  propagation_step: 0.07
  control_steps: [1, 1]
  goal_bias: 1
