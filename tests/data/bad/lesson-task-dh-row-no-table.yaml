# A dh_row task on a robot given by its elementary transforms: it has no D-H table of its own.
lesson: "A row of no table"
units: {angle: deg, length: m}
steps:
  - title: "ETS"
    robot: ../seed-scara-ets.yaml
    task: {dh_row: 1, prompt: "Write row 1"}
