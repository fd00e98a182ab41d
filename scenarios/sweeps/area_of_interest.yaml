# Issue 14's example sweep: the area of interest (paper 1, sec. 4) against
# the desired speed, over the cans in the path and the descending stairs,
# five seeds each: 3 x 3 x 3 x 2 scenarios x 5 seeds = 270 runs.
# travel_per_nod bounds how far the robot moves per full nod, so it sets
# the pitch rate the servo is asked for; look_up_slow_deg is the upper bound
# of the nod when standing still.
name: area_of_interest
scenarios: [../cans_avoided_in_3d.yaml, ../stairs_descending_head_on.yaml]
seeds: [1, 2, 3, 4, 5]
parameters:
  - path: stack.reactive.area_of_interest.travel_per_nod
    values: [0.05, 0.1, 0.2]
  - path: stack.reactive.area_of_interest.look_up_slow_deg
    values: [10, 25, 40]
  - path: task.velocity.linear
    values: [0.2, 0.4, 0.6]
