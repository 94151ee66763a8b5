"""PSL's Plan module (§D.1): a task description in, a list of stages out.

The Plan module prompts an LLM (GPT-4 at temperature 0 in the paper) with the task description and
the six stage termination conditions (§G) and reads back a plan: a list of (object/region,
operator) stages, e.g. [("can", "grasp"), ("bin 1", "place")]. The Sequencing module then moves the
robot to each stage's object and the Learning module acts there until the operator's termination
condition holds. LLMs sometimes name objects or conditions that do not exist; §D.1 deletes those
stages before use ("hallucination filter").

Also here:
- SayCan's planner (§E.4): the same LLM picks from a library of object-centric skills instead.
- Wrong plans on purpose (Fig. C.4): swap the stage order, the objects or the operators.
The LLM client (any OpenAI-compatible chat-completions endpoint, every answer cached on disk so
that reruns are offline and identical) is tasks/psl/llm.py.

The plans themselves (§G's, cached) and each scene's objects live in conf/psl/plans/<family>.yaml,
read through tasks.psl.plans.load.
"""
from __future__ import annotations

import ast
import hashlib
import logging
import re
from dataclasses import dataclass

from tasks.psl import PlanError, one_line
from tasks.psl.llm import ChatClient

log = logging.getLogger(__name__)

# §G's stage termination conditions, in the prompt's order.
OPERATORS = ("grasp", "place", "push", "open", "close", "turn")
SOURCES = ("cached", "llm")
CORRUPTIONS = ("swap", "wrong_object", "wrong_operator")

PAIR_FORMAT = 'a list of (object, operator) pairs, e.g. [("can", "grasp"), ("bin 1", "place")]'


@dataclass(frozen=True)
class Stage:
    """One plan step: go to `object` (an object or region), then act until `operator` holds."""
    object: str
    operator: str


def _norm(text: str) -> str:
    """Case- and whitespace-insensitive form used for every name comparison."""
    return " ".join(str(text).lower().split())


# ---------------------------------------------------------------------------------------------
# Prompts, verbatim from the appendix.

def prompt(description: str) -> str:
    """§G's prompt for one task."""
    return ("Stage termination conditions: (grasp, place, push, open, close, turn). "
            f"Task description: {description.strip().rstrip('.')}. "
            "Give me a simple plan to solve the task using only the stage termination conditions. "
            "Make sure the plan follows the formatting specified below and make sure to take into "
            "account object geometry. Formatting of output: a list in which each element looks "
            "like: (<object/region>, <operator>). Don't output anything else.")


def skill_prompt(skills, description: str) -> str:
    """§E.4's SayCan prompt (its second, longer version); `skills`: the library's skill names."""
    return (f"Given the following library of robot skills: {', '.join(skills)}. "
            f"Task description: {description.strip().rstrip('.')}. "
            "Give me a simple plan to solve the task using only the provided skill library. "
            "Make sure the plan follows the formatting specified below and make sure to take into "
            "account object geometry. Formatting of output: a list of robot skills. "
            "Don't output anything else.")


# ---------------------------------------------------------------------------------------------
# Reading an LLM answer. GPT-4 mostly answers as asked, but §G itself shows a stray quote
# (`("red can', "grasp")`) and a trailing `])`; chat models also add prose and code fences.

_FENCE = re.compile(r"```[^\n`]*\n?(.*?)(?:```|$)", re.DOTALL)
# One pair, quoted or not, in (..) or [..]: the fallback where literal_eval fails (mixed quotes).
_PAIR = re.compile(r"[(\[]\s*([^,()\[\]]+?)\s*,\s*([^,()\[\]]+?)\s*[)\]]")
_STRIP = " \t\r\n'\"`"


def _unfence(text: str) -> str:
    """The inside of the first ``` block that has a list in it, else the whole text."""
    for block in _FENCE.findall(text):
        if "[" in block:
            return block
    return text


def _segment(text: str, start: int) -> tuple[str, bool]:
    """text[start:] up to the `]` that closes the `[` at start; closed=False if none does.

    Brackets are counted without regard to quotes, since the quotes may be the broken part.
    """
    depth = 0
    for i in range(start, len(text)):
        if text[i] == "[":
            depth += 1
        elif text[i] == "]":
            depth -= 1
            if depth == 0:
                return text[start:i + 1], True
    return text[start:], False


def _pairs_literal(value) -> list[tuple[str, str]]:
    if not isinstance(value, (list, tuple)):
        raise PlanError(f"the plan is a {type(value).__name__}, not a list; expected {PAIR_FORMAT}")
    pairs = []
    for i, item in enumerate(value, 1):
        if not (isinstance(item, (list, tuple)) and len(item) == 2
                and all(isinstance(x, str) for x in item)):
            raise PlanError(f"plan element {i} ({one_line(repr(item))}) is not an "
                            f"(object, operator) pair; expected {PAIR_FORMAT}")
        pairs.append((_norm(item[0]), _norm(item[1])))
    return pairs


def _pairs_regex(segment: str, closed: bool) -> list[tuple[str, str]]:
    matches = list(_PAIR.finditer(segment))
    pairs = [(_norm(m.group(1).strip(_STRIP)), _norm(m.group(2).strip(_STRIP))) for m in matches]
    # Anything wordy between the pairs is an element that is not a pair. Past the last pair only
    # a closed list is checked: an unclosed one may run on into prose (a truncated answer).
    end = matches[-1].end() if matches and not closed else len(segment)
    rest = _PAIR.sub(" ", segment[1:end])
    if matches and re.search(r"\w", rest):
        bad = re.search(r"[^\s,()\[\]]+(?:[^,()\[\]]*[^\s,()\[\]])?", rest).group(0)
        raise PlanError(f"plan element {one_line(bad)!r} is not an (object, operator) pair; "
                        f"expected {PAIR_FORMAT}")
    return [(o, op) for o, op in pairs if o and op]


def parse_plan(text: str) -> list[tuple[str, str]]:
    """An LLM answer -> [(object, operator), ...], lower case and stripped.

    Tries each `[` in turn (prose may hold brackets too): Python's literal syntax first, then a
    per-pair pattern that tolerates mismatched quotes, bare words and a missing closing bracket.
    """
    body = _unfence(str(text))
    errors: list[PlanError] = []
    unbalanced = False
    skip_to = 0
    for start in (i for i, c in enumerate(body) if c == "["):
        if start < skip_to:  # inside a list already tried
            continue
        segment, closed = _segment(body, start)
        skip_to = start + len(segment)
        unbalanced |= not closed
        try:
            if closed:
                try:
                    value = ast.literal_eval(segment)
                except (ValueError, SyntaxError, TypeError, MemoryError, RecursionError):
                    pairs = _pairs_regex(segment, closed)
                else:
                    pairs = _pairs_literal(value)
                    if not pairs:
                        raise PlanError(f"the plan is an empty list; expected {PAIR_FORMAT}")
            else:
                pairs = _pairs_regex(segment, closed)
        except PlanError as e:
            errors.append(e)  # a later list may still be the plan
            continue
        if pairs:
            return pairs
    if errors:
        raise errors[0]
    if unbalanced:
        raise PlanError(f"unbalanced brackets in the plan and no (object, operator) pair could be "
                        f"recovered; expected {PAIR_FORMAT}")
    raise PlanError(f"no plan list found in the LLM answer ({one_line(text)[:80]!r}); "
                    f"expected {PAIR_FORMAT}")


def _split(pairs, scene_objects, operators) -> tuple[list[Stage], list[tuple[str, str, str]]]:
    """(kept, dropped) without judging the result: filter_plan's core, strict callers' too."""
    objects = {_norm(name): name for name in scene_objects}
    valid_ops = {_norm(op): op for op in operators}
    kept, dropped = [], []
    for obj, op in pairs:
        reasons = []
        if _norm(obj) not in objects:
            reasons.append(f"unknown object {obj!r}")
        if _norm(op) not in valid_ops:
            reasons.append(f"unknown operator {op!r}")
        if reasons:
            dropped.append((obj, op, " and ".join(reasons)))
        else:
            kept.append(Stage(objects[_norm(obj)], valid_ops[_norm(op)]))
    return kept, dropped


def filter_plan(pairs, scene_objects, operators=OPERATORS
                ) -> tuple[list[Stage], list[tuple[str, str, str]]]:
    """§D.1's pre-processing: drop every stage whose object or operator does not exist.

    Returns the kept stages (objects spelled as in `scene_objects`, so they index its grounding)
    and the dropped ones as (object, operator, reason). Raises PlanError if nothing is left.
    """
    scene_objects = list(scene_objects)
    kept, dropped = _split(pairs, scene_objects, operators)
    if not kept:
        what = "; ".join(f"({o!r}, {op!r}): {why}" for o, op, why in dropped) or "the plan is empty"
        raise PlanError(f"every stage of the plan was hallucinated ({what}); valid objects: "
                        f"{', '.join(scene_objects)}; valid operators: {', '.join(operators)}")
    return kept, dropped


def _warn_dropped(who: str, dropped) -> None:
    for obj, op, why in dropped:
        log.warning("%s plan: dropped hallucinated stage (%r, %r): %s", who, obj, op, why)


# ---------------------------------------------------------------------------------------------
# SayCan (§E.4): the answer is "a list of robot skills" from the library; each skill is mapped to
# the same (object, operator) stage PSL uses so both share the Sequencing module.

def _skill_items(text) -> list[str]:
    """The skills named in an answer: a python-ish list of strings, or one per line/numbered."""
    if isinstance(text, (list, tuple)):
        return [str(s) for s in text]
    body = _unfence(str(text))
    start = body.find("[")
    if start >= 0:
        segment, closed = _segment(body, start)
        try:
            value = ast.literal_eval(segment) if closed else None
        except (ValueError, SyntaxError, TypeError, MemoryError, RecursionError):
            value = None
        if isinstance(value, (list, tuple)) and all(isinstance(s, str) for s in value):
            return list(value)
        quoted = re.findall(r"[\"']([^\"'\n]+)[\"']", segment)
        if quoted:
            return quoted
    items = []
    for line in body.splitlines():
        line = re.sub(r"^\s*(?:\d+\s*[.):]|[-*\u2022])\s*", "", line).strip(_STRIP + ",.;")
        if line:
            items.append(line)
    return items


def _skill_pattern(name: str) -> re.Pattern:
    """A library entry as a pattern: "on/in" also matches "on", "in", "into", "onto"; X captures."""
    words = []
    for word in _norm(name).split(" "):
        if word == "x":
            words.append(r"(?P<x>.+?)")
        elif word == "on/in":
            words.append(r"(?:on/in|onto|into|on|in)")
        else:
            words.append(re.escape(word))
    return re.compile(r"\s+".join(words))


def _skill_operators(skills) -> tuple[str, ...]:
    """PSL's operators plus whatever the library's skills execute (each skill is valid)."""
    return tuple(dict.fromkeys([*OPERATORS, *(str(e["operator"]) for e in skills.values())]))


def _match_skills(text, skills) -> tuple[list[Stage], list[str]]:
    """Each named skill -> Stage via the library; returns the stages and the unknown skills."""
    # Entries without X first, so "place hammer" is not read as some "place ... X".
    library = sorted(skills.items(), key=lambda kv: "x" in _norm(kv[0]).split())
    patterns = [(_skill_pattern(name), entry) for name, entry in library]

    def match(said: str) -> Stage | None:
        for pattern, entry in patterns:
            m = pattern.fullmatch(said)
            if m:
                obj = str(entry.get("object", ""))
                if _norm(obj) == "x":  # the target is whatever the answer named
                    obj = re.sub(r"^(?:the|a|an)\s+", "", m.group("x"))
                return Stage(obj, str(entry["operator"]))
        return None

    stages, unknown = [], []
    for item in _skill_items(text):
        said = _norm(item.strip(_STRIP + ",.;"))
        # "pick can, put can in bin 1" on one line: split it (library names hold no commas).
        pieces = [said] if match(said) or "," not in said else said.split(",")
        for piece in pieces:
            piece = _norm(piece.strip(_STRIP + ".;"))
            stage = match(piece) if piece else None
            if stage:
                stages.append(stage)
            elif piece:
                unknown.append(piece)
    return stages, unknown


def parse_skill_plan(text, skills, scene_objects=None) -> list[Stage]:
    """A SayCan answer -> stages, via the library's {skill: {operator, object}} entries.

    Skills not in the library are dropped, as are (given `scene_objects`) stages whose target is
    not in the scene: the same hallucination filter as PSL's. Raises PlanError if nothing is left.
    """
    stages, unknown = _match_skills(text, skills)
    if unknown:
        log.warning("SayCan plan: dropped skills not in the library: %s", "; ".join(unknown))
    if not stages:
        raise PlanError(f"no skill of the plan is in the skill library (got: "
                        f"{'; '.join(one_line(u) for u in unknown) or 'nothing'}); valid skills: "
                        f"{', '.join(skills)}")
    if scene_objects is not None:
        stages, dropped = filter_plan([(s.object, s.operator) for s in stages], scene_objects,
                                      _skill_operators(skills))
        _warn_dropped("SayCan", dropped)
    return stages


# ---------------------------------------------------------------------------------------------
# Wrong plans (Fig. C.4). Choices come from a hash of (seed, stage), not `random`, so a seed gives
# the same wrong plan on every Python version.

def _pick(options: list[str], seed: int, *salt) -> str:
    digest = hashlib.sha256(repr((seed, *salt)).encode()).digest()
    return options[int.from_bytes(digest[:8], "big") % len(options)]


def corrupt(stages, kind: str, scene_objects, seed: int) -> list[Stage]:
    """A deliberately wrong version of `stages`: swap (reverse the order), wrong_object,
    wrong_operator (each stage gets another scene object / valid operator, fixed by seed)."""
    stages = list(stages)
    if kind == "swap":
        if len(stages) < 2:
            raise PlanError(f"plan.corrupt=swap needs a plan of 2 or more stages; this one has "
                            f"{len(stages)}: nothing to swap")
        return stages[::-1]
    if kind == "wrong_object":
        names = list(scene_objects)
        out = []
        for i, s in enumerate(stages):
            others = [n for n in names if _norm(n) != _norm(s.object)]
            if not others:
                raise PlanError(f"plan.corrupt=wrong_object needs another object than {s.object!r} "
                                f"in the scene; it has only: {', '.join(names) or 'none'}")
            out.append(Stage(_pick(others, seed, kind, i, s.object), s.operator))
        return out
    if kind == "wrong_operator":
        return [Stage(s.object, _pick([op for op in OPERATORS if op != s.operator], seed, kind, i,
                                      s.operator))
                for i, s in enumerate(stages)]
    raise PlanError(f"unknown plan.corrupt {kind!r}; valid: null, {', '.join(CORRUPTIONS)}")


# ---------------------------------------------------------------------------------------------
# Entry points: the PSL env (make_plan), the SayCan baseline (make_skill_plan), the CLI (check).

def check(plan_cfg) -> None:
    """Reject an unknown plan.source / plan.corrupt before anything is written."""
    if plan_cfg["source"] not in SOURCES:
        raise PlanError(f"unknown plan.source {plan_cfg['source']!r}; valid: {', '.join(SOURCES)}")
    kind = plan_cfg.get("corrupt")
    if kind is not None and kind not in CORRUPTIONS:
        raise PlanError(f"unknown plan.corrupt {kind!r}; valid: null, {', '.join(CORRUPTIONS)}")
    if plan_cfg["source"] == "llm":
        llm = plan_cfg.get("llm") or {}
        missing = [k for k in ("url", "model") if not llm.get(k)]
        if missing:
            raise PlanError(f"plan.source=llm needs plan.llm.{missing[0]}")


def _task_entry(family: str, task: str) -> tuple[dict, dict]:
    from tasks.psl import plans  # lazy: the data is only read when a plan is made
    data = plans.load(family)
    tasks = data.get("tasks") or {}
    if task not in tasks:
        raise PlanError(f"no plan for task {family}/{task}; tasks with plans: "
                        f"{', '.join(tasks) or 'none'}")
    return data, tasks[task]


def _finish(stages, plan_cfg, entry, seed) -> list[Stage]:
    kind = plan_cfg.get("corrupt")
    return corrupt(stages, kind, entry["objects"], seed) if kind else stages


def _data_error(family: str, task: str, field: str, what: str) -> PlanError:
    return PlanError(f"conf/psl/plans/{family}.yaml: task {task}'s {field} {what}")


def make_plan(plan_cfg, family: str, task: str, seed: int = 0) -> list[Stage]:
    """The PSL plan for one task: §G's cached plan, or a fresh (disk-cached) LLM answer."""
    check(plan_cfg)
    _, entry = _task_entry(family, task)
    if plan_cfg["source"] == "cached":
        # The data's own plan must ground in its own scene: a mismatch is a data bug, not noise.
        stages, dropped = _split([(o, op) for o, op in entry["plan"]], entry["objects"], OPERATORS)
        if dropped:
            raise _data_error(family, task, "plan", f"names {dropped[0][2]}; valid objects: "
                              f"{', '.join(entry['objects'])}")
        if not stages:
            raise _data_error(family, task, "plan", "is empty")
    else:
        answer = ChatClient.from_cfg(plan_cfg["llm"]).complete(prompt(entry["description"]))
        stages, dropped = filter_plan(parse_plan(answer), entry["objects"])
        _warn_dropped("PSL", dropped)
    return _finish(stages, plan_cfg, entry, seed)


def make_skill_plan(plan_cfg, family: str, task: str, seed: int = 0) -> list[Stage]:
    """The SayCan plan for one task: the cached skill plan, or a fresh LLM answer, as stages."""
    check(plan_cfg)
    data, entry = _task_entry(family, task)
    skills = data["skills"]
    if plan_cfg["source"] == "cached":
        matched, unknown = _match_skills(entry["saycan_plan"], skills)
        if unknown:
            raise _data_error(family, task, "saycan_plan", f"has skills not in the library: "
                              f"{'; '.join(unknown)}")
        if not matched:
            raise _data_error(family, task, "saycan_plan", "is empty")
        stages, dropped = _split([(s.object, s.operator) for s in matched], entry["objects"],
                                 _skill_operators(skills))
        if dropped:
            raise _data_error(family, task, "saycan_plan", f"names {dropped[0][2]}; valid "
                              f"objects: {', '.join(entry['objects'])}")
    else:
        answer = ChatClient.from_cfg(plan_cfg["llm"]).complete(
            skill_prompt(skills, entry["description"]))
        stages = parse_skill_plan(answer, skills, entry["objects"])
    return _finish(stages, plan_cfg, entry, seed)
