# The puma560 preset, its base moved and tilted and a tool added: the spherical-wrist IK formulas
# must hold where no axis lies along a base axis (tests/symbolic/check_derive.py).
name: "tilted-puma"
source: "the puma560 preset with its base moved and tilted and a tool offset, so that no axis lies along a base axis and the shoulder is off the origin (a test of the IK formulas)"
units: {angle: deg, length: m}
joints:
  - {name: "q1", type: revolute, limits: [-160, 160]}
  - {name: "q2", type: revolute, limits: [-45, 225]}
  - {name: "q3", type: revolute, limits: [-225, 45]}
  - {name: "q4", type: revolute, limits: [-110, 170]}
  - {name: "q5", type: revolute, limits: [-100, 100]}
  - {name: "q6", type: revolute, limits: [-266, 266]}
dh:
  convention: standard
  rows:
    - {a: 0, alpha: 90, d: 0, offset: 0}
    - {a: 0.4318, alpha: 0, d: 0, offset: 0}
    - {a: 0.0203, alpha: -90, d: 0.15005, offset: 0}
    - {a: 0, alpha: 90, d: 0.4318, offset: 0}
    - {a: 0, alpha: -90, d: 0, offset: 0}
    - {a: 0, alpha: 0, d: 0, offset: 0}
base: {translation: [0.3, -0.2, 0.5], rpy: [17, -23, 41]}
tool: {translation: [0.02, -0.03, 0.1], rpy: [10, 20, 30]}
