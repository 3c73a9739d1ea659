# A step's CLIK task drops z and relaxes it: a relaxed component must be in the task.
lesson: "Relaxing what is not there"
units: {angle: deg, length: m}
steps:
  - title: "Relax z"
    scene: seed-inverse-ik-start
    clik: {task: [x, y], relax: [z]}
