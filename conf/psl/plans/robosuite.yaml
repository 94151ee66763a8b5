# PSL plan data for the Robosuite tasks (tasks/robosuite.py), read through tasks/psl/plans.py.
# Plain YAML data (not a Hydra group). Sources: PSL appendix §G.1 (descriptions, plans: verbatim,
# the bold markup and the stray ")" after each printed plan stripped, trailing periods dropped);
# §E.4 "Robosuite" (skill library: verbatim, in the paper's order).
#
# Per task:
#   description   §G verbatim.
#   plan          §G verbatim: [object/region, operator] stages.
#   saycan_plan   OURS: the paper prints no SayCan plans; the skill plan an exact planner would
#                 give from the §E.4 library (X filled with a scene object).
#   objects       every plan object, and every other object the scene shows (for hallucination
#                 filtering and wrong-object plans): language name -> grounding:
#                   stage:  the suite's internal target; the Scene's stage is f"{operator} {stage}".
#                           A place target's stage is the object placed there (robosuite's own
#                           placed-flag is per object), e.g. ("bin 1", "place") -> "place can".
#                   bodies: MuJoCo bodies (env.body_names) whose geoms are the object in the
#                           segmentation images.
#                   joint:  for articulated objects, the joint that opening/turning moves.
#                   approach_height: m above the object's estimated centre that a grasp stage
#                           starts from, where seq.approach_height (0.08) is too far for the
#                           learner's 25 steps (Meta-World's hand moves <= 1 cm per step); for
#                           a place target, the height the held object hangs at instead of
#                           seq.place_height (OS-Assembly's hole, whose wall is near).
#                   push_direction: [x, y], where only the push's part this way counts (Kitchen's
#                           kettle: forward); turn_by: axis, a turn read from the principal axis
#                           of the part's points (a knob's bar), not from their mean's angle.
#                   grasp_yaws: degrees about the vertical the hand may also be turned by, in
#                           order, where no "gripper down" pose clears the scene (the door).
#                   reach_in: m a place target's point moves toward the robot's base (xy), for a
#                           region at the edge of the arm's gripper-down reach: bin 1's centre,
#                           the bins' far corner, is 0.86 m from the Panda's base, where no IK
#                           solution holds the hand down; 0.06 m in, the can could not be lowered
#                           into the bin (SayCan: 4 of 4 episodes); 0.09 m in (still 3 cm inside
#                           the bin's can quadrant) it was placed in 4 of 4.
#   stage_operators  (only where the internal operator differs from §G's; none here.)
#
# Skills: each maps to the (operator, object) stage it executes; `object: X` is the target the
# planner fills in, otherwise a key of the task's objects (a skill whose object a task lacks is
# not usable there).
skills:
  "pick can": {operator: grasp, object: can}
  "pick milk": {operator: grasp, object: milk}
  "pick cereal": {operator: grasp, object: cereal}
  "pick bread slice": {operator: grasp, object: bread slice}
  "pick silver nut": {operator: grasp, object: silver nut}
  "pick gold nut": {operator: grasp, object: gold nut}
  "put can on/in X": {operator: place, object: X}
  "put milk on/in X": {operator: place, object: X}
  "put cereal on/in X": {operator: place, object: X}
  "put bread slide on/in X": {operator: place, object: X}   # sic: §E.4 prints "slide" (for "slice")
  "put silver nut on/in X": {operator: place, object: X}
  "put gold nut on/in X": {operator: place, object: X}
  "grasp door handle": {operator: grasp, object: door handle}
  "turn door handle": {operator: turn, object: door handle}
  "pick cube": {operator: grasp, object: red cube}

# PickPlace's bins: the four target bins have no bodies of their own (all four are geoms of the
# body bin2); each holds robosuite's visual marker of the object that goes there (Visual*_main),
# which is what the cameras show at the target: those are the bins' bodies. §G's numbering:
# can -> bin 1, milk -> bin 2, cereal -> bin 3, bread -> bin 4. All four markers are in every
# PickPlace scene; objects other than the task's are moved out of the scene at reset (not listed).
# NutAssembly: the silver nut is robosuite's RoundNut (on peg2, "smetal"), the gold one its
# SquareNut (on peg1, "bmetal"); the one-nut tasks remove the other nut, both pegs stay.
tasks:
  lift:
    description: "lift the red cube"
    plan: [["red cube", "grasp"]]
    saycan_plan: ["pick cube"]                        # ours
    objects:
      "red cube": {stage: cube, bodies: [cube_main]}
      "table": {stage: table, bodies: [table]}
  door:
    description: "open the door"
    # §G grasps the door handle; the suite's one stage is "grasp door" (success: the door open).
    plan: [["door handle", "grasp"]]
    saycan_plan: ["grasp door handle", "turn door handle"]   # ours
    objects:
      # The handle (and latch) is the body Door_latch; turning it moves Door_latch_joint,
      # opening the door Door_hinge.
      # grasp_yaws: no top grasp "gripper down" clears the door panel; turned 90 deg, one does.
      "door handle": {stage: door, bodies: [Door_latch], joint: Door_latch_joint,
                      grasp_yaws: [90, -90]}
      "door": {stage: door, bodies: [Door_door], joint: Door_hinge}
  pick_place_can:
    description: "can goes into bin 1"
    plan: [["can", "grasp"], ["bin 1", "place"]]
    saycan_plan: ["pick can", "put can in bin 1"]     # ours
    objects:
      "can": {stage: can, bodies: [Can_main]}
      "bin 1": {stage: can, bodies: [VisualCan_main], reach_in: 0.09}
      "bin 2": {stage: milk, bodies: [VisualMilk_main]}
      "bin 3": {stage: cereal, bodies: [VisualCereal_main]}
      "bin 4": {stage: bread, bodies: [VisualBread_main]}
  pick_place_milk:
    description: "milk goes into bin 2"
    plan: [["milk", "grasp"], ["bin 2", "place"]]
    saycan_plan: ["pick milk", "put milk in bin 2"]   # ours
    objects:
      "milk": {stage: milk, bodies: [Milk_main]}
      "bin 1": {stage: can, bodies: [VisualCan_main], reach_in: 0.09}
      "bin 2": {stage: milk, bodies: [VisualMilk_main]}
      "bin 3": {stage: cereal, bodies: [VisualCereal_main]}
      "bin 4": {stage: bread, bodies: [VisualBread_main]}
  pick_place_cereal:
    description: "cereal goes into bin 3"
    plan: [["cereal", "grasp"], ["bin 3", "place"]]
    saycan_plan: ["pick cereal", "put cereal in bin 3"]   # ours
    objects:
      "cereal": {stage: cereal, bodies: [Cereal_main]}
      "bin 1": {stage: can, bodies: [VisualCan_main], reach_in: 0.09}
      "bin 2": {stage: milk, bodies: [VisualMilk_main]}
      "bin 3": {stage: cereal, bodies: [VisualCereal_main]}
      "bin 4": {stage: bread, bodies: [VisualBread_main]}
  pick_place_bread:
    description: "bread slice goes into bin 4"
    plan: [["bread slice", "grasp"], ["bin 4", "place"]]
    saycan_plan: ["pick bread slice", "put bread slide in bin 4"]   # ours ("slide": the library's spelling)
    objects:
      "bread slice": {stage: bread, bodies: [Bread_main]}
      "bin 1": {stage: can, bodies: [VisualCan_main], reach_in: 0.09}
      "bin 2": {stage: milk, bodies: [VisualMilk_main]}
      "bin 3": {stage: cereal, bodies: [VisualCereal_main]}
      "bin 4": {stage: bread, bodies: [VisualBread_main]}
  pick_place_can_bread:
    description: "can goes into bin 1, bread slice in bin 4"
    plan: [["can", "grasp"], ["bin 1", "place"], ["bread slice", "grasp"], ["bin 4", "place"]]
    saycan_plan: ["pick can", "put can in bin 1", "pick bread slice", "put bread slide in bin 4"]   # ours
    objects:
      "can": {stage: can, bodies: [Can_main]}
      "bread slice": {stage: bread, bodies: [Bread_main]}
      "bin 1": {stage: can, bodies: [VisualCan_main], reach_in: 0.09}
      "bin 2": {stage: milk, bodies: [VisualMilk_main]}
      "bin 3": {stage: cereal, bodies: [VisualCereal_main]}
      "bin 4": {stage: bread, bodies: [VisualBread_main]}
  pick_place_cereal_milk:
    description: "milk goes into in bin 2, cereal in bin 3"   # sic: "into in", §G
    plan: [["cereal", "grasp"], ["bin 3", "place"], ["milk", "grasp"], ["bin 2", "place"]]
    saycan_plan: ["pick cereal", "put cereal in bin 3", "pick milk", "put milk in bin 2"]   # ours
    objects:
      "cereal": {stage: cereal, bodies: [Cereal_main]}
      "milk": {stage: milk, bodies: [Milk_main]}
      "bin 1": {stage: can, bodies: [VisualCan_main], reach_in: 0.09}
      "bin 2": {stage: milk, bodies: [VisualMilk_main]}
      "bin 3": {stage: cereal, bodies: [VisualCereal_main]}
      "bin 4": {stage: bread, bodies: [VisualBread_main]}
  nut_assembly:
    description: "The silver nut goes on the silver peg and the gold nut goes on the gold peg"
    plan: [["silver nut", "grasp"], ["silver peg", "place"], ["gold nut", "grasp"], ["gold peg", "place"]]
    saycan_plan: ["pick silver nut", "put silver nut on silver peg", "pick gold nut", "put gold nut on gold peg"]   # ours
    objects:
      "silver nut": {stage: roundnut, bodies: [RoundNut_main]}
      "silver peg": {stage: roundnut, bodies: [peg2]}
      "gold nut": {stage: squarenut, bodies: [SquareNut_main]}
      "gold peg": {stage: squarenut, bodies: [peg1]}
  nut_assembly_round:
    description: "The silver nut goes on the silver peg"
    plan: [["silver nut", "grasp"], ["silver peg", "place"]]
    saycan_plan: ["pick silver nut", "put silver nut on silver peg"]   # ours
    objects:
      "silver nut": {stage: roundnut, bodies: [RoundNut_main]}
      "silver peg": {stage: roundnut, bodies: [peg2]}
      "gold peg": {stage: squarenut, bodies: [peg1]}
  nut_assembly_square:
    description: "The gold nut goes on the gold peg"
    plan: [["gold nut", "grasp"], ["gold peg", "place"]]
    saycan_plan: ["pick gold nut", "put gold nut on gold peg"]   # ours
    objects:
      "gold nut": {stage: squarenut, bodies: [SquareNut_main]}
      "gold peg": {stage: squarenut, bodies: [peg1]}
      "silver peg": {stage: roundnut, bodies: [peg2]}
