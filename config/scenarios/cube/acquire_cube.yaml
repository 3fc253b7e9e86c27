# The cube on its pedestal: acquire (approach at (29, 0, 8.5) in, seed C.8),
# close under the cube's slip controller (config/fuzzy/slip_cube.yaml), lift
# 5 in and hold.
name: acquire_cube
description: acquire the cube on its faces, lift and hold
daemon_config: ../../tactusd.yaml
object: cube
seed: 1

limits:
  max_time_s: 60
  settle_s: 0.5

steps:
  - enable
  - acquire: {timeout_s: 30}
  - wait: {duration_s: 2.0}
