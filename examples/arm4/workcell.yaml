# A workcell for the four-joint arm of examples/arm4 (a family file: see mnp_drake/family_files.py). Lengths in
# metres, angles in radians; {low, high} is a uniform draw per environment. Environments 0-199 are the seen
# split (training data), 200-249 the unseen split (evaluation).
name: arm4_workcell
workspace_dim: 3
robots: []
seen: 200
unseen: 50
objects:
  - kind: table
    name: table
    position: {low: [0.45, -0.1, 0.12], high: [0.6, 0.1, 0.2]}   # centre of the table top's upper face
    size: {low: [0.35, 0.6], high: [0.45, 0.9]}
    height: {low: 0.12, high: 0.2}
  - kind: box
    name: cube
    count: {low: 1, high: 3}
    position: {low: [0.4, -0.3, 0.25], high: [0.6, 0.3, 0.35]}
    size: {low: [0.04, 0.04, 0.04], high: [0.1, 0.1, 0.15]}
    yaw: {low: -3.1416, high: 3.1416}
  - kind: shelf
    name: shelf
    position: {low: [-0.25, 0.5, 0.0], high: [0.25, 0.6, 0.0]}
    size: {low: [0.5, 0.25, 0.7], high: [0.7, 0.35, 0.9]}
    levels: {low: 1, high: 2}
    yaw: 1.5708
