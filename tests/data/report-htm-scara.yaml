# The seed report's chapter-1 SCARA as its homogeneous transforms give it (eqs. 1.3-1.6): the arm
# along +y at q = 0 (ERRATA 2), the base height d0 = 0 as a factor of its own, and the tool
# Rz(q4) Rx(180) that ERRATA 1 puts in place of eq. 1.6's reflection.
name: report-htm-scara
source: "Seed report ch. 1 eqs. 1.3-1.6 (arm along +y), tool per ERRATA 1"
units: {angle: deg, length: m}
joints:
  - {name: q1, type: revolute, limits: [-90, 90]}
  - {name: q2, type: revolute, limits: [-90, 45]}
  - {name: d3, type: prismatic, limits: [0.25, 1.0]}
  - {name: q4, type: revolute, limits: [-180, 180]}
ets: ["Rz(q1)", "ty(0.5)", "Rz(q2)", "ty(0.5)", "tz(0)", "tz(d3)", "Rz(q4)", "Rx(180)"]
