# Minimised from a scene-file fuzzer finding: an alias to an anchored key read past the end of the
# reader's anchor table (undefined behaviour, a crash). The key's text is now the alias's value.
&k name: bad-scene-alias
robot: *k
units: {angle: deg, length: m}
path:
  waypoints: [[0.6, 0.5, 0.5], [0.7, 0.5, 0.6]]
  segments:
    - {type: line, duration: 10}
