"""The PSL plan data (conf/psl/plans/<family>.yaml) covers every manipulation task, reproduces the
suites' stage lists exactly, and grounds in the scenes: its bodies and joints exist and every
plan object is seen by a calibrated camera after reset."""
import re
from pathlib import Path

import pytest

import tasks
from tasks.psl import plans
from tests.conftest import compose_cfg

pytestmark = pytest.mark.extended   # every task's plan data against its built scene (~2 min)

ROOT = Path(__file__).resolve().parent.parent
FAMILIES = ("robosuite", "metaworld", "kitchen", "obstructed")
OPERATORS = ("grasp", "place", "push", "open", "close", "turn")
METAWORLD_PSL = ("assembly", "disassemble", "hammer", "bin_picking")

# The stage names the suites hard-coded before the plans became data (the regression check).
EXPECTED = {
    "robosuite/lift": ["grasp cube"],
    "robosuite/door": ["grasp door"],
    "robosuite/pick_place_can": ["grasp can", "place can"],
    "robosuite/pick_place_milk": ["grasp milk", "place milk"],
    "robosuite/pick_place_cereal": ["grasp cereal", "place cereal"],
    "robosuite/pick_place_bread": ["grasp bread", "place bread"],
    "robosuite/pick_place_can_bread": ["grasp can", "place can", "grasp bread", "place bread"],
    "robosuite/pick_place_cereal_milk": ["grasp cereal", "place cereal", "grasp milk",
                                         "place milk"],
    "robosuite/nut_assembly": ["grasp roundnut", "place roundnut", "grasp squarenut",
                               "place squarenut"],
    "robosuite/nut_assembly_round": ["grasp roundnut", "place roundnut"],
    "robosuite/nut_assembly_square": ["grasp squarenut", "place squarenut"],
    "metaworld/assembly": ["grasp wrench", "place peg"],
    "metaworld/disassemble": ["grasp wrench"],
    "metaworld/hammer": ["grasp hammer", "push nail"],
    "metaworld/bin_picking": ["grasp cube", "place blue bin"],
    "kitchen/microwave": ["open microwave"],
    "kitchen/slide_cabinet": ["open slide cabinet"],
    "kitchen/light_switch": ["turn light switch"],
    "kitchen/top_left_burner": ["turn top left burner"],
    "kitchen/kettle": ["push kettle"],
    "kitchen/ms3": ["push kettle", "turn light switch", "turn top left burner"],
    "kitchen/ms4": ["open microwave", "push kettle", "turn light switch", "turn top left burner"],
    "kitchen/ms5": ["open microwave", "push kettle", "turn light switch", "turn top left burner",
                    "open slide cabinet"],
    "kitchen/ms7": ["open microwave", "push kettle", "turn light switch", "turn top left burner",
                    "open slide cabinet", "turn bottom right burner", "open hinge cabinet"],
    "kitchen/ms10": ["open microwave", "push kettle", "turn light switch", "turn top left burner",
                     "open slide cabinet", "turn bottom right burner", "open hinge cabinet",
                     "turn top right burner", "turn bottom left burner", "close microwave"],
    "obstructed/lift": ["grasp can"],
    "obstructed/push": ["push block"],
    "obstructed/assembly": ["place empty hole"],
}
TASKS = tuple(EXPECTED)


def entry(task: str) -> dict:
    family, name = task.split("/")
    return plans.load(family)["tasks"][name]


def configs(family: str) -> set[str]:
    names = {p.stem for p in (ROOT / "conf" / "task" / family).glob("*.yaml") if p.stem != "base"}
    return names & set(METAWORLD_PSL) if family == "metaworld" else names


# ------------------------------------------------------------------------------ the data alone

@pytest.mark.parametrize("family", FAMILIES)
def test_every_task_config_has_plan_data(family):
    data = plans.load(family)
    assert set(data) == {"skills", "tasks"}
    suite_tasks = {t.split("/")[1] for t in TASKS if t.startswith(family)}
    assert set(data["tasks"]) == configs(family) == suite_tasks


def test_stage_names_are_the_ones_the_suites_hard_coded():
    for task, names in EXPECTED.items():
        assert [f"{op} {target}" for op, target in plans.stages(*task.split("/"))] == names, task
    # not a PSL task: the suite's one "solve" stage
    assert plans.stages("metaworld", "reach") is None


def test_the_suites_read_their_plans_from_the_data():
    from tasks import kitchen, obstructed, robosuite
    assert {name: list(stages) for name, stages in kitchen.TASKS.items()} == {
        t.split("/")[1]: names for t, names in EXPECTED.items() if t.startswith("kitchen/")}
    for module, family in ((robosuite, "robosuite"), (obstructed, "obstructed")):
        for name in module.TASKS:
            _, plan, _ = module.make_args(name)
            assert [f"{op} {target}" for op, target in plan] == EXPECTED[f"{family}/{name}"]


@pytest.mark.parametrize("task", TASKS)
def test_plans_name_known_objects_and_operators(task):
    e = entry(task)
    assert e["description"] and e["description"] == e["description"].strip()
    assert e["plan"] and all(len(stage) == 2 for stage in e["plan"])
    for obj, operator in e["plan"]:
        assert obj in e["objects"], obj
        assert operator in OPERATORS, operator
    assert all(op in OPERATORS for op in e.get("stage_operators", []))
    if "stage_operators" in e:
        assert len(e["stage_operators"]) == len(e["plan"])
        assert [op for _, op in e["plan"]] != e["stage_operators"]   # only where they differ
    assert len(e["objects"]) >= 2   # a wrong-object plan has another object to pick
    for name, grounding in e["objects"].items():
        assert set(grounding) <= {"stage", "bodies", "joint", "part", "grasp_part",
                                  "approach_height", "place_height", "push_distance",
                                  "lift", "turn_angle", "slide_distance", "grasp_yaws",
                                  "push_direction", "turn_by", "reach_in"}, name
        assert 0 <= grounding.get("reach_in", 0) < 0.2, name
        assert grounding.get("turn_by", "axis") == "axis", name
        assert grounding["stage"] and grounding["bodies"], name
        assert all(isinstance(y, (int, float)) for y in grounding.get("grasp_yaws", [])), name
        if "push_direction" in grounding:   # a unit-free xy direction in the world frame
            assert len(grounding["push_direction"]) == 2 and any(grounding["push_direction"]), name


def _skill_pattern(skill: str) -> re.Pattern:
    words = [r"(?P<x>.+)" if w == "X" else r"(?:on/in|onto|into|on|in)" if w == "on/in"
             else re.escape(w) for w in skill.split()]
    return re.compile(r"\s+".join(words))


@pytest.mark.parametrize("family", FAMILIES)
def test_skills_map_to_operators_and_saycan_plans_use_them(family):
    data = plans.load(family)
    for skill, target in data["skills"].items():
        assert target["operator"] in OPERATORS, skill
        assert target["object"], skill
    for name, e in data["tasks"].items():
        assert e["saycan_plan"], name
        for said in e["saycan_plan"]:
            # Templates without X first ("place hammer" is not some "place ... X").
            for skill, target in sorted(data["skills"].items(),
                                        key=lambda kv: "X" in kv[0].split()):
                match = _skill_pattern(skill).fullmatch(said)
                if match:
                    obj = match.group("x") if target["object"] == "X" else target["object"]
                    assert obj in e["objects"], (name, said, obj)
                    break
            else:
                pytest.fail(f"{family}/{name}: {said!r} matches no skill of the library")


# ------------------------------------------------------------------------- grounded in scenes

@pytest.fixture(scope="module")
def scenes():
    """task -> what one reset of its env shows (each env built once, then closed)."""
    cache = {}

    def get(task):
        if task not in cache:
            cfg = compose_cfg(f"task={task}", "task.obs=fixed", "task.segmentation=true",
                              "task.image_size=128").task
            env = tasks.make(cfg, seed=0)
            try:
                td = env.reset()
                model = env.scene.model
                cache[task] = {
                    "stage_names": list(env.stage_names), "body_names": list(env.body_names),
                    "joints": {model.joint(j).name for j in range(model.njnt)},
                    "segmentation": {cam: td[f"segmentation_{cam}"].numpy()
                                     for cam in cfg.fixed_cameras}}
            finally:
                env.close()
        return cache[task]
    return get


@pytest.mark.parametrize("task", TASKS)
def test_grounding_exists_in_the_scene_and_plan_objects_are_seen(task, scenes):
    scene, e = scenes(task), entry(task)
    assert scene["stage_names"] == EXPECTED[task]
    for name, grounding in e["objects"].items():
        missing = set(grounding["bodies"]) - set(scene["body_names"])
        assert not missing, f"{name}: no bodies {sorted(missing)} in the model"
        if "joint" in grounding:
            assert grounding["joint"] in scene["joints"], name
    for name in dict.fromkeys(obj for obj, _ in e["plan"]):
        ids = [scene["body_names"].index(b) for b in e["objects"][name]["bodies"]]
        pixels = {cam: int(sum((seg == i).sum() for i in ids))
                  for cam, seg in scene["segmentation"].items()}
        assert max(pixels.values()) >= 1, f"{task}: {name!r} is seen by no fixed camera: {pixels}"
