name: bad-arm
source: "Kinelab bad-input corpus"
units: {angle: deg, length: m}
joints:
  - {name: q1, type: revolute, limits: *range}
  - {name: q2, type: revolute, limits: [-90, 90]}
dh:
  convention: standard
  rows:
    - {a: 0.5, alpha: 0, d: 0}
    - {a: 0.5, alpha: 0, d: 0}
