lesson: "A moment after the run"
units: {angle: deg, length: m}
steps:
  - title: "The end"
    scene: seed-inverse
    display: {time: 90}
