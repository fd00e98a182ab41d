# Issue 14's example sweep: the area of interest (paper 1, sec. 3.3) against
# the desired speed, over the cans in the path and the descending stairs,
# five seeds each: 5 x 3 x 3 x 2 scenarios x 5 seeds = 450 runs.
# max_rate_deg is the servo's pitch-rate limit per scan (the paper's 6 deg;
# min_rate_deg lowered so the limit alone decides); look_up_slow_deg is the
# upper bound of the nod when standing still. Its report
# (nodsim report DIR --out report.html) shows where collisions start: below
# about 1 deg per scan the nod is too slow to see the can in time.
name: area_of_interest
scenarios: [../cans_avoided_in_3d.yaml, ../stairs_descending_head_on.yaml]
seeds: [1, 2, 3, 4, 5]
parameters:
  - path: stack.reactive.area_of_interest.min_rate_deg
    values: [0.1]
  - path: stack.reactive.area_of_interest.max_rate_deg
    values: [0.5, 1, 2, 4, 6]
  - path: stack.reactive.area_of_interest.look_up_slow_deg
    values: [10, 25, 40]
  - path: task.velocity.linear
    values: [0.3, 0.6, 0.9]
