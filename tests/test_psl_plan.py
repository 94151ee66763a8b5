"""PSL's Plan module (tasks/psl/plan.py): parsing and filtering LLM answers, prompts, the cached
LLM client against a local fake endpoint, wrong plans, SayCan skill plans, and the real plan
data."""
import http.server
import json
import re
import socket
import sys
import threading
import types
from pathlib import Path

import pytest

from tasks import TaskConfigError
from tasks.psl import plan
from tasks.psl.plan import PlanError, Stage

ROOT = Path(__file__).resolve().parent.parent
SCENE = {"can": {}, "bin 1": {}, "bin 2": {}, "red can": {}, "milk": {}}


def filtered(text, scene=SCENE):
    return plan.filter_plan(plan.parse_plan(text), scene)[0]


CAN_PLAN = [Stage("can", "grasp"), Stage("bin 1", "place")]
GOOD = {  # LLM answer -> the plan after parsing and §D.1's filter
    "prose around": 'Sure! Here is the plan:\n[("can", "grasp"), ("bin 1", "place")]\nDone.',
    "code fence": '```python\n[("can", "grasp"), ("bin 1", "place")]\n```',
    "single quotes": "[('can', 'grasp'), ('bin 1', 'place')]",
    "mixed quotes (§G OS-Lift)": ("[(\"red can', \"grasp\")]", [Stage("red can", "grasp")]),
    "uppercase and spaces": "[(' Can ', 'GRASP'), ('BIN  1', 'Place')]",
    "trailing ]) (§G RS-PickPlace)": '[("can", "grasp"), ("bin 1", "place")])',
    "newlines inside": '[\n  ("can",\n   "grasp"),\n  ("bin 1", "place")\n]\n',
    "pairs in brackets": '[["can", "grasp"], ["bin 1", "place"]]',
    "bare words": "[(can, grasp), (bin 1, place)]",
    "unclosed list": '[("can", "grasp"), ("bin 1", "place")',
    "brackets in prose first":
        'Conditions ["grasp", "place"] [v1]: [("can", "grasp"), ("bin 1", "place")]',
    "unknown object dropped":
        ('[("can", "grasp"), ("bin 7", "place"), ("bin 1", "place")]', CAN_PLAN),
    "unknown operator dropped":
        ('[("can", "grasp"), ("can", "shake"), ("bin 1", "place")]', CAN_PLAN),
    "hallucinated object and operator":
        ('[("table", "wipe"), ("can", "grasp"), ("bin 1", "place")]', CAN_PLAN),
}
BAD = {  # LLM answer -> PlanError message part
    "empty list": ("[]", "empty list"),
    "unbalanced, nothing recoverable": ('[("can", "gra', "unbalanced brackets"),
    "non-pair element": ('[("can", "grasp"), "place"]',
                         "element 2 ('place') is not an (object, operator) pair"),
    "triple": ('[("can", "grasp", "fast")]', "is not an (object, operator) pair"),
    "non-pair, mixed quotes": ("[(\"can', \"grasp\"), (\"bin')]",
                               "is not an (object, operator) pair"),
    "only prose": ("I am sorry, I cannot help with that.", "no plan list found"),
    "all stages hallucinated": ('[("table", "grasp"), ("can", "wipe")]',
                                "every stage of the plan was hallucinated"),
}


@pytest.mark.parametrize("name", GOOD)
def test_llm_answers_parse_and_filter(name):
    text, expected = GOOD[name] if isinstance(GOOD[name], tuple) else (GOOD[name], CAN_PLAN)
    assert filtered(text) == expected


@pytest.mark.parametrize("name", BAD)
def test_bad_llm_answers_raise_one_line(name):
    text, message = BAD[name]
    with pytest.raises(PlanError) as info:
        filtered(text)
    assert message in str(info.value) and "\n" not in str(info.value)
    assert isinstance(info.value, TaskConfigError)  # the CLI's one line + exit 2


def test_filter_reports_what_it_dropped_and_why():
    kept, dropped = plan.filter_plan([("Can", "grasp"), ("bin 7", "place"), ("milk", "shake")],
                                     SCENE)
    assert kept == [Stage("can", "grasp")]
    assert dropped == [("bin 7", "place", "unknown object 'bin 7'"),
                       ("milk", "shake", "unknown operator 'shake'")]
    valid = r"valid objects: can, bin 1.*valid operators: grasp, place"
    with pytest.raises(PlanError, match=valid):
        plan.filter_plan([("bin 7", "place")], SCENE)


def test_prompt_is_the_appendix_template():
    assert plan.prompt("lift the red cube") == (
        "Stage termination conditions: (grasp, place, push, open, close, turn). Task "
        "description: lift the red cube. Give me a simple plan to solve the task using only the "
        "stage termination conditions. Make sure the plan follows the formatting specified below "
        "and make sure to take into account object geometry. Formatting of output: a list in "
        "which each element looks like: (<object/region>, <operator>). Don't output anything "
        "else.")
    assert plan.prompt("can goes into bin 1.") == plan.prompt("can goes into bin 1")
    assert plan.skill_prompt(["pick can", "put can on/in X"], "can goes into bin 1") == (
        "Given the following library of robot skills: pick can, put can on/in X. Task "
        "description: can goes into bin 1. Give me a simple plan to solve the task using only the "
        "provided skill library. Make sure the plan follows the formatting specified below and "
        "make sure to take into account object geometry. Formatting of output: a list of robot "
        "skills. Don't output anything else.")


# ----------------------------------------------------------------------------- the LLM client

@pytest.fixture
def no_proxy(monkeypatch):
    for var in ("http_proxy", "HTTP_PROXY", "https_proxy", "HTTPS_PROXY", "all_proxy", "ALL_PROXY"):
        monkeypatch.delenv(var, raising=False)
    monkeypatch.setenv("no_proxy", "127.0.0.1,localhost")
    monkeypatch.setenv("TEST_PLAN_KEY", "sk-test")


@pytest.fixture
def endpoint(no_proxy):
    """A fake OpenAI-compatible endpoint on 127.0.0.1; records each request it gets."""
    requests = []
    reply_text = ['[("can", "grasp")]']  # what the "LLM" answers; a test may change it

    class Handler(http.server.BaseHTTPRequestHandler):
        def do_POST(self):
            body = json.loads(self.rfile.read(int(self.headers["Content-Length"])))
            requests.append({"path": self.path, "auth": self.headers["Authorization"],
                             "body": body})
            reply = json.dumps({"choices": [{"message": {"role": "assistant",
                                                         "content": reply_text[0]}}]}).encode()
            self.send_response(200)
            self.send_header("Content-Type", "application/json")
            self.send_header("Content-Length", str(len(reply)))
            self.end_headers()
            self.wfile.write(reply)

        def log_message(self, *args):
            pass

    server = http.server.HTTPServer(("127.0.0.1", 0), Handler)
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    server.reply_text = reply_text
    yield server, requests
    server.shutdown()
    server.server_close()


SKILLS_FOR_DATA = {"pick can": {"operator": "grasp", "object": "can"},
                   "put can on/in X": {"operator": "place", "object": "X"}}


def client(url, tmp_path, key_env="TEST_PLAN_KEY"):
    return plan.ChatClient(url, "gpt-4", key_env, timeout_s=5, cache_dir=tmp_path / "plans")


def test_client_asks_once_then_answers_from_cache_offline(endpoint, tmp_path):
    server, requests = endpoint
    url = f"http://127.0.0.1:{server.server_address[1]}/v1"
    chat = client(url, tmp_path)
    assert chat.complete("my prompt") == '[("can", "grasp")]'
    assert requests == [{"path": "/v1/chat/completions", "auth": "Bearer sk-test", "body": {
        "model": "gpt-4", "temperature": 0,
        "messages": [{"role": "user", "content": "my prompt"}]}}]
    record = json.loads(chat.cache_path("my prompt").read_text())
    assert record == {"model": "gpt-4", "prompt": "my prompt", "response": '[("can", "grasp")]',
                      "url": url}
    assert [p.suffix for p in (tmp_path / "plans").iterdir()] == [".json"]  # no tmp file left

    server.shutdown()
    server.server_close()
    offline = client(url, tmp_path, key_env="UNSET_PLAN_KEY")
    assert offline.complete("my prompt") == '[("can", "grasp")]'
    assert len(requests) == 1
    with pytest.raises(PlanError, match="unreachable"):  # a new prompt does need the endpoint
        chat.complete("another prompt")


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def test_unreachable_endpoint_is_one_line(no_proxy, tmp_path):
    url = f"http://127.0.0.1:{free_port()}/v1"
    with pytest.raises(PlanError) as info:
        client(url, tmp_path).complete("p")
    message = str(info.value)
    assert message.startswith(f"plan.llm.url {url} unreachable: ")
    assert message.endswith("; use plan.source=cached or check the endpoint")
    assert "\n" not in message
    assert not (tmp_path / "plans").exists() or not any((tmp_path / "plans").iterdir())


def test_missing_api_key_names_the_variable(no_proxy, monkeypatch, tmp_path):
    monkeypatch.delenv("UNSET_PLAN_KEY", raising=False)
    with pytest.raises(PlanError, match="UNSET_PLAN_KEY"):
        url = f"http://127.0.0.1:{free_port()}/v1"
        client(url, tmp_path, key_env="UNSET_PLAN_KEY").complete("p")


FAKE_DATA = {"skills": SKILLS_FOR_DATA, "tasks": {"can": {
    "description": "can goes into bin 1.", "plan": [["can", "grasp"], ["bin 1", "place"]],
    "saycan_plan": ["pick can", "put can in bin 1"],
    "objects": {"can": {"stage": "can"}, "bin 1": {"stage": "bin1"}, "bin 2": {"stage": "bin2"}}}}}


@pytest.fixture
def fake_data(monkeypatch):
    """tasks.psl.plans replaced by a loader of FAKE_DATA, whether or not the real one exists."""
    import tasks.psl
    module = types.ModuleType("tasks.psl.plans")
    module.load = lambda family: FAKE_DATA
    monkeypatch.setitem(sys.modules, "tasks.psl.plans", module)
    monkeypatch.setattr(tasks.psl, "plans", module, raising=False)


def test_make_plan_from_the_llm_filters_and_corrupts(endpoint, fake_data, tmp_path):
    server, requests = endpoint
    server.reply_text[0] = 'Plan:\n[("Can", "grasp"), ("bin 1", "place"), ("table", "wipe")])'
    llm = {"url": f"http://127.0.0.1:{server.server_address[1]}/v1", "model": "gpt-4",
           "api_key_env": "TEST_PLAN_KEY", "timeout_s": 5, "cache_dir": str(tmp_path)}
    cfg = {"source": "llm", "corrupt": None, "llm": llm}
    assert plan.make_plan(cfg, "robosuite", "can") == CAN_PLAN
    assert requests[0]["body"]["messages"][0]["content"] == plan.prompt("can goes into bin 1")
    assert plan.make_plan({**cfg, "corrupt": "swap"}, "robosuite", "can") == CAN_PLAN[::-1]
    assert len(requests) == 1  # the second call was answered from the cache
    assert plan.make_plan({"source": "cached", "corrupt": None}, "robosuite", "can") == CAN_PLAN

    server.reply_text[0] = "['pick can', 'put can in bin 2']"
    assert plan.make_skill_plan(cfg, "robosuite", "can") == [Stage("can", "grasp"),
                                                             Stage("bin 2", "place")]
    assert requests[1]["body"]["messages"][0]["content"].startswith(
        "Given the following library of robot skills: pick can, put can on/in X. Task "
        "description: can goes into bin 1. Give me")
    cached = {"source": "cached", "corrupt": None}
    assert plan.make_skill_plan(cached, "robosuite", "can") == CAN_PLAN
    with pytest.raises(PlanError, match="no plan for task robosuite/lift; tasks with plans: can"):
        plan.make_plan({"source": "cached", "corrupt": None}, "robosuite", "lift")
    with pytest.raises(PlanError, match="valid: cached, llm"):
        plan.make_plan({"source": "oracle", "corrupt": None}, "robosuite", "can")


# ----------------------------------------------------------------------------- wrong plans

TWO_STAGE = [Stage("can", "grasp"), Stage("bin 1", "place")]


@pytest.mark.parametrize("kind", plan.CORRUPTIONS)
def test_corruptions_change_the_plan_deterministically(kind):
    wrong = plan.corrupt(TWO_STAGE, kind, SCENE, seed=0)
    assert wrong != TWO_STAGE and len(wrong) == len(TWO_STAGE)
    assert wrong == plan.corrupt(TWO_STAGE, kind, SCENE, seed=0)
    for good, bad in zip(TWO_STAGE, wrong):
        if kind == "wrong_object":
            assert bad.object != good.object and bad.object in SCENE
            assert bad.operator == good.operator
        if kind == "wrong_operator":
            assert bad.operator != good.operator and bad.operator in plan.OPERATORS
    if kind != "swap":  # some seed gives another wrong plan
        assert any(plan.corrupt(TWO_STAGE, kind, SCENE, seed=s) != wrong for s in range(1, 20))


def test_corrupt_errors():
    with pytest.raises(PlanError, match="nothing to swap"):
        plan.corrupt([Stage("can", "grasp")], "swap", SCENE, seed=0)
    with pytest.raises(PlanError, match="valid: null, swap, wrong_object, wrong_operator"):
        plan.corrupt(TWO_STAGE, "shuffle", SCENE, seed=0)
    with pytest.raises(PlanError, match="another object"):
        plan.corrupt([Stage("can", "grasp")], "wrong_object", {"can": {}}, seed=0)


def test_check_validates_up_front():
    plan.check({"source": "cached", "corrupt": None})
    plan.check({"source": "llm", "corrupt": "swap", "llm": {"url": "http://x", "model": "m"}})
    with pytest.raises(PlanError, match="unknown plan.source 'gpt'; valid: cached, llm"):
        plan.check({"source": "gpt", "corrupt": None})
    with pytest.raises(PlanError, match="unknown plan.corrupt 'x'; valid: null, swap"):
        plan.check({"source": "cached", "corrupt": "x"})


# ----------------------------------------------------------------------------- SayCan

SKILLS = {
    "pick can": {"operator": "grasp", "object": "can"},
    "put can on/in X": {"operator": "place", "object": "X"},
    "place hammer": {"operator": "place", "object": "hammer"},
    "place cube on/in X": {"operator": "place", "object": "X"},
}


@pytest.mark.parametrize("answer", [
    '["pick can", "put can in bin 1"]',
    "['pick can', 'put can on bin 1']",
    "```\n['Pick can', 'put can on/in bin 1']\n```",
    "1. pick can\n2. put can into the bin 1.",
    "- pick can\n- put can in bin 1",
    "pick can, put can in bin 1",
    "Here is the plan:\n[\"pick can\", 'put can in bin 1']",
])
def test_skill_plans_map_to_stages(answer):
    assert plan.parse_skill_plan(answer, SKILLS) == [Stage("can", "grasp"), Stage("bin 1", "place")]


def test_skill_plan_drops_unknown_skills_and_objects():
    assert plan.parse_skill_plan('["pick can", "fly away", "put can in bin 9", "put can in bin 1"]',
                                 SKILLS, SCENE) == [Stage("can", "grasp"), Stage("bin 1", "place")]
    assert plan.parse_skill_plan(["place hammer"], SKILLS) == [Stage("hammer", "place")]
    with pytest.raises(PlanError, match="no skill of the plan is in the skill library"):
        plan.parse_skill_plan('["fly away"]', SKILLS)
    with pytest.raises(PlanError, match="hallucinated"):
        plan.parse_skill_plan('["put can in bin 9"]', SKILLS, SCENE)


# ----------------------------------------------------------------------------- the real data

# §G's plans by task description (OS-Lift's and OS-Assembly's stray quote mended).
APPENDIX_PLANS = {
    "can goes into bin 1": [("can", "grasp"), ("bin 1", "place")],
    "cereal goes into bin 3": [("cereal", "grasp"), ("bin 3", "place")],
    "milk goes into bin 2": [("milk", "grasp"), ("bin 2", "place")],
    "bread slice goes into bin 4": [("bread slice", "grasp"), ("bin 4", "place")],
    "can goes into bin 1, bread slice in bin 4": [("can", "grasp"), ("bin 1", "place"),
                                                  ("bread slice", "grasp"), ("bin 4", "place")],
    "milk goes into in bin 2, cereal in bin 3": [("cereal", "grasp"), ("bin 3", "place"),
                                                 ("milk", "grasp"), ("bin 2", "place")],
    "the silver nut goes on the silver peg and the gold nut goes on the gold peg": [
        ("silver nut", "grasp"), ("silver peg", "place"), ("gold nut", "grasp"),
        ("gold peg", "place")],
    "the gold nut goes on the gold peg": [("gold nut", "grasp"), ("gold peg", "place")],
    "the silver nut goes on the silver peg": [("silver nut", "grasp"), ("silver peg", "place")],
    "lift the red cube": [("red cube", "grasp")],
    "open the door": [("door handle", "grasp")],
    "put the green wrench on the maroon peg": [("green wrench", "grasp"), ("maroon peg", "place")],
    "remove the green wrench from the peg": [("green wrench", "grasp")],
    "use the red hammer to push in the nail": [("red hammer", "grasp"), ("nail", "push")],
    "move the cube in the red bin into the blue bin": [("cube in red bin", "grasp"),
                                                       ("blue bin", "place")],
    "pull the microwave door open": [("microwave door handle", "open")],
    "use the rightmost vertical bar to slide the door": [("rightmost vertical bar", "open")],
    "use the round knob to flick the light switch": [("knob", "turn")],
    "rotate the top left burner with the red tip": [("top left burner with the red tip", "turn")],
    "move the kettle forward": [("kettle", "push")],
    "lift red can from wooden bin": [("red can", "grasp")],
    "move the table leg, which is already in your hand, into the empty hole":
        [("empty hole", "place")],
    "push the red block onto the green circle": [("red block", "grasp")],
}
FAMILIES = ("robosuite", "metaworld", "kitchen", "obstructed")


def real_data(family):
    plans = pytest.importorskip("tasks.psl.plans")  # skipped only until the data lands
    if not (ROOT / "conf" / "psl" / "plans" / f"{family}.yaml").exists():
        pytest.skip(f"conf/psl/plans/{family}.yaml not written yet")
    return plans.load(family)


@pytest.mark.parametrize("family", FAMILIES)
def test_cached_plans_are_the_appendix_plans(family):
    data = real_data(family)
    cfg = {"source": "cached", "corrupt": None}
    assert data["tasks"]
    for task, entry in data["tasks"].items():
        stages = plan.make_plan(cfg, family, task)
        assert [(s.object, s.operator) for s in stages] == [tuple(p) for p in entry["plan"]], task
        key = " ".join(entry["description"].lower().rstrip(".").split())
        if key in APPENDIX_PLANS:
            assert [(s.object, s.operator) for s in stages] == APPENDIX_PLANS[key], task
        assert plan.make_skill_plan(cfg, family, task), task  # every cached SayCan plan parses


@pytest.mark.parametrize("family", FAMILIES)
def test_task_without_plan_names_those_with_one(family):
    data = real_data(family)
    message = f"no plan for task {family}/nope; tasks with plans: " + ", ".join(data["tasks"])
    with pytest.raises(PlanError, match=re.escape(message)):
        plan.make_plan({"source": "cached", "corrupt": None}, family, "nope")
