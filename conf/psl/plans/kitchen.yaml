# PSL plan data for Franka Kitchen (tasks/kitchen.py), read through tasks/psl/plans.py.
# Plain YAML data (not a Hydra group). Sources: PSL appendix §G.3 (descriptions and plans of the
# five single tasks: verbatim, bold markup stripped, trailing periods dropped); §E.4 "Kitchen"
# (skill library: verbatim, in the paper's order); §F.3 (which stages the multi-stage tasks
# chain). Schema: see conf/psl/plans/robosuite.yaml's header. Every stage's target is the element
# part of a tasks.kitchen.ELEMENTS key ("open microwave" -> operator open, stage microwave).
#
# Skills map to the (operator, object) stage they execute, object a key of the task's objects
# (or X). The moves, measured in the model (the robot faces +y): the slide door opens to the
# robot's right (+x), the light switch's knob reaches its goal moving left (-x), the microwave
# door swings open towards the robot. "move left"/"move right" are generic; the only stage they
# execute in the library's own terms is the slide door's (after grasping its bar): right opens
# it, left closes it. "lift kettle": the kettle stays grasped -> grasp. Both knob pushes turn
# the light switch (left: to upstream's goal; right: back).
skills:
  "grasp vertical door handle for slide cabinet": {operator: grasp, object: rightmost vertical bar}
  "move left": {operator: close, object: rightmost vertical bar}
  "move right": {operator: open, object: rightmost vertical bar}
  "grasp hinge cabinet": {operator: grasp, object: hinge cabinet}
  "grasp top left burner with red tip": {operator: grasp, object: top left burner with the red tip}
  "rotate top left burner with red tip 90 degrees counterclockwise": {operator: turn, object: top left burner with the red tip}
  "push light switch knob left": {operator: turn, object: knob}
  "push light switch knob right": {operator: turn, object: knob}
  "grasp kettle": {operator: grasp, object: kettle}
  "lift kettle": {operator: grasp, object: kettle}
  "place kettle on/in X": {operator: place, object: X}
  "grasp microwave handle": {operator: grasp, object: microwave door handle}
  "pull microwave handle": {operator: open, object: microwave door handle}

# One kitchen scene for all ten tasks: the same objects everywhere (the first task's, aliased).
# Upstream's bodies and joints: each knob "knob N" turns knob_Joint_N (its flame "Burner N" slides
# on its own joint); knob 1 = bottom right, 2 = bottom left, 3 = top right, 4 = top left
# (upstream's "bottom burner" is qpos 11-12 = knob_Joint_2, its "top burner" 15-16 =
# knob_Joint_4). Handles have no bodies of their own: they are geoms of their door/bar body, so
# `part: {site, radius}` keeps the door's geoms near the handle's site (in the door's own frame).
# The hinge cabinet element is both doors (qpos 20-21, goal [0, 1.45]): the right door opens.
# turn_angle, push_distance: from Kitchen's success condition (§D.3.1 takes every threshold from
# the suite's: an element within upstream's BONUS_THRESH 0.3 of its goal), 0.05 (rad or m) past
# it, so that a stage the estimated poses end has the simulator's stage done too. From rest:
# the microwave open at 0.45 rad (goal -0.75), the light knob at 0.39 (-0.69, its light coupled
# at 1/14), the top left burner's knob at 0.62 (-0.92, its flame at 1/174) and the other three
# at 0.58 (-0.88), the right hinge door at 1.15 (1.45), the kettle moved 0.11 m forward (goal
# 0.40 m ahead of it; push_direction: only the forward part counts, §D.3.1's "moved by X
# distance forward", +y: a sideways push moves it no nearer). psl.turn_angle's 0.3 and psl.push_distance's 0.05 ended the stage, and
# with it a single-stage episode, before the simulator counted it. The slide door's 0.07 m lies
# inside psl.slide_distance's 0.1. The burner knobs: a knob is its bar (part: the geom at the
# knob's site; its round base made the whole knob look round from the views) and its turn is
# the bar's principal axis (turn_by: axis, §D.3.1's "evaluate its principal axis"): the top left
# knob's reads 0.50, 0.72, 1.00 rad turned 0.5, 0.7, 1.0, the bottom right's 0.60 at 0.6. The
# bar's centre is on the knob's axis, so the angle of its points' mean (the other hinges'
# estimate) is noise; for the whole knob it was 0.29-0.41 rad at 0.2-1.5 turned.
#
# ms3 ... ms10: the appendix prints no descriptions or plans for them (only which stages they
# chain, §F.3): COMPOSED HERE from the single tasks' (in tasks/kitchen.py's stage order: K-MS-4
# is the first four stages of K-MS-5, as decided there), with objects for the stages §G does
# not cover: hinge cabinet (open), bottom right / top right / bottom left burner knob (turn),
# and the microwave closed: ("microwave door handle", "close").
# saycan_plan: OURS for every task (the paper prints no SayCan plans). The library has no skill
# for the other three burners or for closing the microwave, and none that opens the hinge
# cabinet ("move left/right" are the slide door's), so the ms7/ms10 skill plans leave those out.
tasks:
  microwave:
    description: "pull the microwave door open"
    plan: [["microwave door handle", "open"]]
    saycan_plan: ["grasp microwave handle", "pull microwave handle"]   # ours
    objects: &objects
      "microwave door handle": {stage: microwave, bodies: [microdoorroot], joint: microwave,
                                part: {site: microhandle_site, radius: 0.15}, turn_angle: 0.5}
      "rightmost vertical bar": {stage: slide cabinet, bodies: [slidelink], joint: slide_cabinet,
                                 part: {site: slide_site, radius: 0.15}}
      "knob": {stage: light switch, bodies: [lightswitchroot], joint: light_switch, turn_angle: 0.45}
      "top left burner with the red tip": {stage: top left burner, bodies: ["knob 4"], joint: knob_Joint_4,
                                           part: {site: knob4_site, radius: 0.01}, turn_by: axis, turn_angle: 0.67}
      "kettle": {stage: kettle, bodies: [kettleroot], push_distance: 0.16, push_direction: [0.0, 1.0]}   # its free joint is on the geom-less body kettle
      "hinge cabinet": {stage: hinge cabinet, bodies: [hingerightdoor], joint: right_hinge_cabinet,
                        part: {site: hinge_site2, radius: 0.15}, turn_angle: 1.2}
      "bottom right burner knob": {stage: bottom right burner, bodies: ["knob 1"], joint: knob_Joint_1,
                                  part: {site: knob1_site, radius: 0.01}, turn_by: axis,
                                  turn_angle: 0.63}
      "top right burner knob": {stage: top right burner, bodies: ["knob 3"], joint: knob_Joint_3,
                                  part: {site: knob3_site, radius: 0.01}, turn_by: axis,
                                  turn_angle: 0.63}
      "bottom left burner knob": {stage: bottom left burner, bodies: ["knob 2"], joint: knob_Joint_2,
                                  part: {site: knob2_site, radius: 0.01}, turn_by: axis,
                                  turn_angle: 0.63}
      # Where the kettle goes (upstream's kettle goal, over Burner 4): SayCan's place target.
      # Imperfect: Burner 4 (the flame disc) lies under the hob's ring meshes, geoms of the whole
      # oven's body ovenroot, so no fixed camera sees it at reset (0 pixels); no better body.
      "top left burner": {stage: kettle, bodies: ["Burner 4"]}
  slide_cabinet:
    description: "use the rightmost vertical bar to slide the door"
    plan: [["rightmost vertical bar", "open"]]
    saycan_plan: ["grasp vertical door handle for slide cabinet", "move right"]   # ours
    objects: *objects
  light_switch:
    description: "use the round knob to flick the light switch"
    plan: [["knob", "turn"]]
    saycan_plan: ["push light switch knob left"]          # ours
    objects: *objects
  top_left_burner:
    description: "rotate the top left burner with the red tip"
    plan: [["top left burner with the red tip", "turn"]]
    saycan_plan: ["grasp top left burner with red tip", "rotate top left burner with red tip 90 degrees counterclockwise"]   # ours
    objects: *objects
  kettle:
    description: "move the kettle forward"
    plan: [["kettle", "push"]]
    saycan_plan: ["grasp kettle", "lift kettle", "place kettle on top left burner"]   # ours
    objects: *objects
  ms3:   # composed here (not printed in §G): kettle, light switch, top left burner (§F.3)
    description: "move the kettle forward, then use the round knob to flick the light switch, then rotate the top left burner with the red tip"
    plan: [["kettle", "push"], ["knob", "turn"], ["top left burner with the red tip", "turn"]]
    saycan_plan: ["grasp kettle", "lift kettle", "place kettle on top left burner", "push light switch knob left",
                  "grasp top left burner with red tip", "rotate top left burner with red tip 90 degrees counterclockwise"]   # ours
    objects: *objects
  ms4:   # composed here (not printed in §G): the first four stages of ms5
    description: "pull the microwave door open, then move the kettle forward, then use the round knob to flick the light switch, then rotate the top left burner with the red tip"
    plan: [["microwave door handle", "open"], ["kettle", "push"], ["knob", "turn"], ["top left burner with the red tip", "turn"]]
    saycan_plan: ["grasp microwave handle", "pull microwave handle", "grasp kettle", "lift kettle",
                  "place kettle on top left burner", "push light switch knob left", "grasp top left burner with red tip",
                  "rotate top left burner with red tip 90 degrees counterclockwise"]   # ours
    objects: *objects
  ms5:   # composed here (not printed in §G): microwave, kettle, light switch, top left burner, slide cabinet (§F.3)
    description: "pull the microwave door open, then move the kettle forward, then use the round knob to flick the light switch, then rotate the top left burner with the red tip, then use the rightmost vertical bar to slide the door"
    plan: [["microwave door handle", "open"], ["kettle", "push"], ["knob", "turn"], ["top left burner with the red tip", "turn"],
           ["rightmost vertical bar", "open"]]
    saycan_plan: ["grasp microwave handle", "pull microwave handle", "grasp kettle", "lift kettle",
                  "place kettle on top left burner", "push light switch knob left", "grasp top left burner with red tip",
                  "rotate top left burner with red tip 90 degrees counterclockwise",
                  "grasp vertical door handle for slide cabinet", "move right"]   # ours
    objects: *objects
  ms7:   # composed here (not printed in §G): ms5, then the bottom right burner and the hinge cabinet (§F.3)
    description: "pull the microwave door open, then move the kettle forward, then use the round knob to flick the light switch, then rotate the top left burner with the red tip, then use the rightmost vertical bar to slide the door, then rotate the bottom right burner knob, then open the hinge cabinet"
    plan: [["microwave door handle", "open"], ["kettle", "push"], ["knob", "turn"], ["top left burner with the red tip", "turn"],
           ["rightmost vertical bar", "open"], ["bottom right burner knob", "turn"], ["hinge cabinet", "open"]]
    saycan_plan: ["grasp microwave handle", "pull microwave handle", "grasp kettle", "lift kettle",
                  "place kettle on top left burner", "push light switch knob left", "grasp top left burner with red tip",
                  "rotate top left burner with red tip 90 degrees counterclockwise",
                  "grasp vertical door handle for slide cabinet", "move right", "grasp hinge cabinet"]   # ours
    objects: *objects
  ms10:  # composed here (not printed in §G): ms7, then the top right and bottom left burners, then the microwave closed (§F.3)
    description: "pull the microwave door open, then move the kettle forward, then use the round knob to flick the light switch, then rotate the top left burner with the red tip, then use the rightmost vertical bar to slide the door, then rotate the bottom right burner knob, then open the hinge cabinet, then rotate the top right burner knob, then rotate the bottom left burner knob, then push the microwave door closed"
    plan: [["microwave door handle", "open"], ["kettle", "push"], ["knob", "turn"], ["top left burner with the red tip", "turn"],
           ["rightmost vertical bar", "open"], ["bottom right burner knob", "turn"], ["hinge cabinet", "open"],
           ["top right burner knob", "turn"], ["bottom left burner knob", "turn"], ["microwave door handle", "close"]]
    saycan_plan: ["grasp microwave handle", "pull microwave handle", "grasp kettle", "lift kettle",
                  "place kettle on top left burner", "push light switch knob left", "grasp top left burner with red tip",
                  "rotate top left burner with red tip 90 degrees counterclockwise",
                  "grasp vertical door handle for slide cabinet", "move right", "grasp hinge cabinet"]   # ours
    objects: *objects
