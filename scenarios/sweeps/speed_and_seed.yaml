# A first sweep (issue 14): the desired speed over the cans crossing the path
# and the descending stairs, 3 seeds each. `nodsim sweep` runs each of the
# 2 x 3 x 3 = 18 runs as its own `nodsim run --seed S --set PATH=VALUE`.
name: speed_and_seed
scenarios: [../cans_crossing_the_path.yaml, ../stairs_descending_head_on.yaml]
seeds: [1, 2, 3]
parameters:
  - path: task.velocity.linear
    values: [0.2, 0.3, 0.5]
