# PSL plan data for the Obstructed suite (tasks/obstructed.py), read through tasks/psl/plans.py.
# Plain YAML data (not a Hydra group). Sources: PSL appendix §G.4 (descriptions, plans: verbatim,
# bold markup stripped, trailing periods dropped; OS-Lift's ("red can', "grasp") and
# OS-Assembly's ("empty hole', "place") mismatched quotes fixed); §E.4 "Obstructed-Suite" (skill
# library: verbatim, in the paper's order). Schema: see conf/psl/plans/robosuite.yaml's header.
#
# Skills map to the (operator, object) stage they execute, object a key of the task's objects
# (or X). "move table leg" executes none of PSL's six conditions: the leg stays held while it
# moves -> grasp at the leg.
skills:
  "grasp can": {operator: grasp, object: red can}
  "place can in bin": {operator: place, object: wooden bin}
  "insert table leg in X": {operator: place, object: X}
  "move table leg": {operator: grasp, object: table leg}
  "grasp cube": {operator: grasp, object: red block}
  "place cube on table": {operator: place, object: table}
  "push cube": {operator: push, object: red block}

# saycan_plan: OURS (the paper prints no SayCan plans).
# Bodies: the obstacles of each task are the geoms of one body, obstacles.
tasks:
  lift:
    description: "lift red can from wooden bin"
    plan: [["red can", "grasp"]]
    saycan_plan: ["grasp can"]                            # ours
    objects:
      # lift: from the suite's success condition (the can's bottom 1 cm above the walls: its
      # centre 0.158 m above where it stands), 1 cm past it; psl.lift's 2 cm ended the episode
      # with the can still inside the bin.
      "red can": {stage: can, bodies: [can_main], lift: 0.17}
      "wooden bin": {stage: wooden bin, bodies: [obstacles]}   # its four walls are all of obstacles
  push:
    description: "push the red block onto the green circle"
    # §G's plan is [("red block", "grasp")] verbatim; the suite's one stage is "push block" (the
    # block pushed to the goal), so the operator is overridden for the internal stage only.
    plan: [["red block", "grasp"]]
    stage_operators: [push]
    saycan_plan: ["push cube"]                            # ours
    objects:
      # Imperfect: our block is green (rgba 0.1 0.6 0.1), not red as the description says.
      # push_distance: from the suite's success condition (the block within 3 cm of the goal, 15
      # cm ahead of it: 0.12 m pushed), 1 cm past it; psl.push_distance's 5 cm ended the episode
      # with the block 10 cm short.
      "red block": {stage: block, bodies: [block_main], push_distance: 0.13}
      # The green circle is the site push_goal, which segmentation does not show (sites are no
      # geoms); no body of its own: obstacles holds it (with the channel walls).
      "green circle": {stage: green circle, bodies: [obstacles]}
      "table": {stage: table, bodies: [table]}
  assembly:
    description: "move the table leg, which is already in your hand, into the empty hole"
    plan: [["empty hole", "place"]]
    saycan_plan: ["insert table leg in empty hole"]       # ours
    objects:
      # The hole has no body of its own (it is the gap between four plate boxes of obstacles,
      # with the three standing legs and the wall): its pixels are its floor's, the geom of
      # obstacles at the site hole (tasks/obstructed.py); 16 points at reset, their mean 1.6 cm
      # from the hole's centre. place_height: from the suite's success condition (the leg's tip
      # 2 cm below the plate's top, within 1 cm of the hole's centre). The leg's points' mean
      # (its visible part) stands 0.096 m over the floor with the tip at that depth, 0.093 m
      # 5 mm further in, 0.112 m with the tip on the plate (measured by IK moves above the
      # hole): 0.095 holds only once the tip is in. The plate stops a leg that is not over the
      # hole, so psl.place_radius's 5 cm suffices across. approach_height: the leg hangs 0.12 m
      # over the floor, its tip ~2 cm over the plate; at seq.place_height's 0.08 (and its
      # back-offs) no IK solution cleared the wall and plate.
      "empty hole": {stage: empty hole, bodies: [obstacles], part: {site: hole, radius: 0.005},
                     place_height: 0.095, approach_height: 0.14}
      "table leg": {stage: table leg, bodies: [leg]}      # fixed in the gripper
