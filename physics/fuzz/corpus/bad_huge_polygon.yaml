length_unit: mm
robot: {radius: 10, mass: 1, start: [0, 0]}
goal: {position: [50, 0], radius: 10}
bodies:
  - {name: p, shape: convex_polygon, height: 5, category: fixed, pose: [0, 100, 1e300],
     vertices: [[-1e300, -1e300], [1e300, -1e300], [1e300, 1e300], [-1e300, 1e300]]}
