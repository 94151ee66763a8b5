# PSL plan data for the four Meta-World tasks PSL evaluates (tasks/metaworld.py), read through
# tasks/psl/plans.py. Any other Meta-World task has no entry: it stays one stage, ("solve", name).
# Plain YAML data (not a Hydra group). Sources: PSL appendix §G.2 (descriptions, plans: verbatim,
# bold markup stripped, trailing periods dropped); §E.4 "Metaworld" (skill library: verbatim, in
# the paper's order). Schema: see conf/psl/plans/robosuite.yaml's header.
#
# Skills map to the (operator, object) stage they execute, object a key of the task's objects
# (or X, the target the planner names). Two skills execute no stage of PSL's six of their own;
# they are mapped to the condition that holds while they run:
#   "lift wrench": the wrench stays grasped -> grasp; "place hammer" names no target: put the
#   hammer down where it is -> place at the hammer.
skills:
  "grasp cube": {operator: grasp, object: cube in red bin}
  "place cube on/in X": {operator: place, object: X}
  "grasp hammer": {operator: grasp, object: red hammer}
  "place hammer": {operator: place, object: red hammer}
  "hit nail with hammer": {operator: push, object: nail}
  "grasp wrench": {operator: grasp, object: green wrench}
  "lift wrench": {operator: grasp, object: green wrench}

# Bodies: Meta-World's wrench is the body asmbly_peg (child of RoundNut, which has no geoms), the
# peg the body peg; the hammer the body hammer (child of hammerbody), the nail nail_link (in
# the box hammerblock), pushed in along NailSlideJoint; Bin-Picking's cube is objA (green, in
# the red bin binA), the goal bin binB (blue).
# approach_height: OURS, from the official PSL code's Meta-World grasp targets (2 cm above the
# cube, 3 cm above the wrench, 5 cm above the hammer; planseqlearn/mnm/metaworld_mp_env.py):
# from seq.approach_height's 8 cm the scripted grasp (algo=saycan) finished no grasp in 25 steps
# on bin picking (0 of 5 episodes), from 2 cm 3 of 5.
# push_distance: from Meta-World's success condition (NailSlideJoint > 0.09: the nail driven
# 9 cm; §D.3.1 takes every threshold from the environment's success condition): at
# psl.push_distance's 5 cm the stage ended, and with it the episode, with the nail ~7 cm in.
# place_height: OURS, from Meta-World's success condition (the cube within 5 cm of the goal on
# the blue bin's floor): the cube's estimated centre within 1 cm (z) of the bin's (the mean of
# its walls' and floor's points) is the cube at rest on that floor; psl.place_height's 4 cm holds
# while it is still carried 5 cm above it, and ends the episode before it is in.
# grasp_part: OURS: the wrench is grasped by its handle (Meta-World's own scripted policy aims at
# the handle's site RoundNut-8) and placed as a whole, its ring over the peg; the mean of the
# whole wrench lies in the ring's hole, where the fingers close on nothing.
# saycan_plan: OURS (the paper prints no SayCan plans). The library has no skill that puts the
# wrench on a peg, so MW-Assembly's skill plan stops at lifting it.
tasks:
  assembly:
    description: "put the green wrench on the maroon peg"
    plan: [["green wrench", "grasp"], ["maroon peg", "place"]]
    saycan_plan: ["grasp wrench", "lift wrench"]          # ours
    objects:
      "green wrench": {stage: wrench, bodies: [asmbly_peg], approach_height: 0.03,
                       grasp_part: {site: RoundNut-8, radius: 0.02}}
      "maroon peg": {stage: peg, bodies: [peg]}
  disassemble:
    description: "remove the green wrench from the peg"
    plan: [["green wrench", "grasp"]]
    saycan_plan: ["grasp wrench", "lift wrench"]          # ours
    objects:
      # lift: from Meta-World's success condition (the wrench 0.15 m above where it rests on
      # the peg), 1 cm past it; psl.lift's 2 cm ended the episode with the wrench on the peg.
      "green wrench": {stage: wrench, bodies: [asmbly_peg], approach_height: 0.03, lift: 0.16,
                       grasp_part: {site: RoundNut-8, radius: 0.02}}
      "peg": {stage: peg, bodies: [peg]}
  hammer:
    description: "use the red hammer to push in the nail"
    plan: [["red hammer", "grasp"], ["nail", "push"]]
    saycan_plan: ["grasp hammer", "hit nail with hammer"]  # ours
    objects:
      "red hammer": {stage: hammer, bodies: [hammer], approach_height: 0.05}
      "nail": {stage: nail, bodies: [nail_link], joint: NailSlideJoint, push_distance: 0.09}
  bin_picking:
    description: "move the cube in the red bin into the blue bin"
    plan: [["cube in red bin", "grasp"], ["blue bin", "place"]]
    saycan_plan: ["grasp cube", "place cube in blue bin"]  # ours
    objects:
      "cube in red bin": {stage: cube, bodies: [objA], approach_height: 0.02}
      "blue bin": {stage: blue bin, bodies: [binB], place_height: 0.01}
      "red bin": {stage: red bin, bodies: [binA]}
