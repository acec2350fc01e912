length_unit: m
robot: {radius: 1, mass: 1, start: [0, 0]}
goal: {position: [5, 5], radius: 1}
bodies: []
