# The SCARA arm of the seed report, as ERRATA.md's first section defines it: the arm lies along +x
# at q = 0, z = d0 + d3 with d0 = 0, and the tool z axis points down (tool = Rx(180 deg), so the
# tool frame is Rz(q1 + q2 + q4) Rx(180 deg), a proper rotation, not the seed's eq. 1.6 reflection).
name: seed-scara
source: "Seed report ch. 2 (workspace code) with ERRATA.md: a1 = a2 = 0.5 m, d0 = 0, q1 in [-90, 90] deg, q2 in [-90, 45] deg, d3 in [0.25, 1] m, q4 unlimited (taken as [-180, 180] deg)"
units:
  angle: deg
  length: m
joints:
  - {name: q1, type: revolute, limits: [-90, 90]}
  - {name: q2, type: revolute, limits: [-90, 45]}
  - {name: d3, type: prismatic, limits: [0.25, 1.0]}
  - {name: q4, type: revolute, limits: [-180, 180]}
dh:
  convention: standard
  rows:
    - {a: 0.5, alpha: 0, d: 0}     # theta = q1
    - {a: 0.5, alpha: 0, d: 0}     # theta = q2
    - {a: 0, alpha: 0, theta: 0}   # d = d3, along +z: the tool rises with d3
    - {a: 0, alpha: 0, d: 0}       # theta = q4
tool:
  rpy: [180, 0, 0]                 # tool z pointing down
# Meshes (made by render/tools/make_seed_scara_meshes.cpp), each in its link's D-H frame.
visuals:
  - {link: 0, mesh: ../meshes/seed-scara/base.obj, colour: [0.35, 0.37, 0.42]}
  - {link: 1, mesh: ../meshes/seed-scara/link1.obj, colour: [0.93, 0.55, 0.16]}
  - {link: 2, mesh: ../meshes/seed-scara/link2.obj, colour: [0.95, 0.68, 0.25]}
  - {link: 3, mesh: ../meshes/seed-scara/quill.obj, colour: [0.78, 0.8, 0.84]}
  - {link: 4, mesh: ../meshes/seed-scara/gripper.stl, colour: [0.25, 0.27, 0.3]}
