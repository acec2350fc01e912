length_unit: mm
world: {friction: {pairs: [{between: [robot, nothing], mu: 1}, {between: [a], mu: x}]}}
robot: {radius: 10, mass: 1, start: [0, 0]}
goal: {position: [50, 0], radius: 10}
bodies: []
