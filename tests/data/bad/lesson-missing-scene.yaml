lesson: "A scene file that is not there"
steps:
  - title: "Nowhere"
    scene: no-such-folder/scene.yaml
