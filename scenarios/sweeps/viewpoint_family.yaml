# The viewpoint family of issue 13, ten seeds each, as one sweep: how its
# success rates are measured (results.csv: outcome per scenario and seed).
# Add parameters to compare a stack flag, e.g.
#   - {path: stack.viewpoint.tracker.merge_outlines, values: [false, true]}
name: viewpoint_family
scenarios:
  - ../families/viewpoint_bar_040_right.yaml
  - ../families/viewpoint_bar_050_left.yaml
  - ../families/viewpoint_bin_1m6.yaml
  - ../families/viewpoint_bin_3m.yaml
  - ../families/viewpoint_bin_before_cabinet.yaml
  - ../families/viewpoint_box_30deg_left.yaml
  - ../families/viewpoint_box_40deg_right.yaml
  - ../families/viewpoint_box_against_wall.yaml
  - ../families/viewpoint_cabinet_2m6.yaml
  - ../families/viewpoint_chair_2m.yaml
  - ../families/viewpoint_search_bin_behind.yaml
  - ../families/viewpoint_search_box_left.yaml
  - ../families/viewpoint_small_box_1m2.yaml
  - ../families/viewpoint_small_box_3m5.yaml
  - ../families/viewpoint_table_overhang.yaml
  - ../families/viewpoint_two_boxes.yaml
seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
