# A course's own two-link arm, with a mesh of its own on its first link (a lesson exported as one
# HTML file carries this file, its scene and the mesh).
name: course-arm
units: {angle: deg, length: m}
joints:
  - {name: q1, type: revolute, limits: [-170, 170]}
  - {name: q2, type: revolute, limits: [-150, 150]}
dh:
  convention: standard
  rows:
    - {a: 0.6, alpha: 0, d: 0}
    - {a: 0.4, alpha: 0, d: 0}
visuals:
  - {link: 1, mesh: ../meshes/wedge.stl, colour: [0.2, 0.5, 0.8]}
