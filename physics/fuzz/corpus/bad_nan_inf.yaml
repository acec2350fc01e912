length_unit: mm
robot: {radius: .inf, mass: .nan, start: [0, 0]}
goal: {position: [50, 0], radius: 10}
bodies: []
