length_unit: mm
robot: {radius: 1e400, mass: 1, start: [0, 0]}
goal: {position: [50, 0], radius: 10}
bodies: []
