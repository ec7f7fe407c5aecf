"""Hostile inputs through the CLI: generate a fresh corpus of every reader's kind, run each, count outcomes.

Each case is a file (or an option value) made from a valid seed input by one seeded mutation, run as
`tidyplan VERB ...` in a forked child (own process group, killed at --timeout). Outcomes:

  clean        a one-line `tidyplan VERB: error: ...` (argparse's usage line above it allowed), non-zero exit
  accepted     exit 0 on an input that is valid or may be either
  wrong-accept exit 0 on an input the mutation made invalid, or an answer holding nan
  wrong-reject a clean error on an input the mutation kept valid (CRLF, BOM, NFD spelling, ...)
  traceback    a Python traceback on stderr;  unclean: any other failure output
  hang         still running at the time limit;  crash: killed by a signal (segfault, abort)

    .venv/bin/python bench/bench_hostile.py --n 2100 --seed 7      # prints the table; JSON in bench/results
"""

from __future__ import annotations

import argparse
import collections
import json
import os
import random
import re
import signal
import sys
import tempfile
import time
import traceback
from pathlib import Path

for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS", "NUMBA_NUM_THREADS"):
    os.environ.setdefault(_var, "1")  # the parent forks: no thread pools in it

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

INVALID, VALID, EITHER = "invalid", "valid", "either"

# ---------------------------------------------------------------------------------------------- seeds
OBJECTS = ["tea", "coffee", "rice", "pasta", "salt", "pepper", "jam", "honey", "beans", "corn"]


def seed_files(work: Path) -> dict[str, Path]:
    """Valid inputs of every kind (and the files the commands need beside them)."""
    import yaml

    from tidyplan.planning import Scene, build_problem
    from tidyplan.preferences import PreferenceModel, Ratings

    rng = random.Random(0)
    groups = [OBJECTS[:5], OBJECTS[5:]]
    rows = ["user,object_a,object_b,rating"]
    for u in range(8):
        for i, a in enumerate(OBJECTS):
            for b in OBJECTS[i + 1:]:
                same = any(a in g and b in g for g in groups)
                if rng.random() < 0.6:
                    rows.append(f"u{u},{a},{b},{1 if same ^ (rng.random() < 0.1) else 0}")
    f = {}
    f["survey"] = work / "survey.csv"
    f["survey"].write_text("\n".join(rows) + "\n")
    f["model"] = work / "model.json"
    PreferenceModel(max_iter=100).fit(Ratings.from_csv(f["survey"])).save(f["model"])
    f["probes"] = work / "probes.csv"
    f["probes"].write_text("object_a,object_b,rating\ntea,coffee,1\ntea,salt,0\nsalt,pepper,1\n")
    f["pairs"] = work / "pairs.csv"
    f["pairs"].write_text("object_a,object_b\ntea,rice\njam,honey\ncorn,tea\n")
    f["arrangement"] = work / "arrangement.yaml"
    f["arrangement"].write_text("shelf_1: [tea, coffee]\nshelf_2: [salt, pepper]\nshelf_3: []\n")
    scene = Scene("table", ["table", "shelf_1", "shelf_2"], {"tea": "table", "rice": "shelf_1", "olive oil": "table"},
                  capacity={"shelf_1": 3, "shelf_2": 2})
    f["scene"] = work / "scene.yaml"
    f["scene"].write_text(yaml.safe_dump(scene.to_dict(), sort_keys=False))
    f["assignment"] = work / "assignment.yaml"
    f["assignment"].write_text("tea: shelf_2\nolive oil: shelf_1\n")
    f["pddl"] = work / "problem.pddl"
    build_problem(scene, {"tea": "shelf_2", "olive oil": "shelf_1"}).write(f["pddl"])
    f["simscene"] = work / "simscene.yaml"
    f["simscene"].write_text(
        "objects:\n  tea: shelf_1\n  Olive Oil: shelf_2\n  rice: table\nseed: 3\nworld: {shelves: 3, boxes: 1}\n"
        "placements:\n  tea: {u: 0.1, v: 0.12, yaw: 10}\n"
        "views:\n  low: {eye: [0.0, -1.0, 0.8], target: [0.0, 0.0, 0.8], fov: 60, width: 160, height: 120}\n")
    f["simscene-small"] = work / "simscene-small.yaml"
    f["simscene-small"].write_text("objects:\n  tea: shelf_1\n  rice: shelf_2\nworld: {shelves: 2}\n")
    f["catalog"] = work / "catalog.yaml"
    f["catalog"].write_text("dictionary: DICT_4X4_250\ndefault: {size: [0.08, 0.08, 0.12], colour: [0.6, 0.6, 0.6, 1]}\n"
                            "first_free_marker: 100\nobjects:\n  tea: {marker: 18, size: [0.12, 0.07, 0.07], colour: [0.3, 0.6, 0.35, 1]}\n"
                            "  rice: {marker: 14, size: [0.10, 0.06, 0.16], colour: [0.95, 0.95, 0.9, 1]}\n")
    f["hierarchy"] = work / "hierarchy.yaml"
    f["hierarchy"].write_text("name: shop\ntree:\n  food:\n    drinks: [tea, coffee]\n    staples: [rice, pasta]\n"
                              "  spices: [salt, pepper]\nsynonyms:\n  drinks: [beverages]\n")
    f["taxonomy"] = work / "taxonomy.txt"
    f["taxonomy"].write_text("# shop\n1 - Food\n2 - Food > Drinks\n3 - Food > Drinks > Tea\n4 - Food > Staples > Rice\n")
    f["place-arrangement"] = work / "place-arrangement.yaml"
    f["place-arrangement"].write_text("shelf_1: [coffee]\nshelf_2: [rice]\n")
    return f


# ----------------------------------------------------------------------------------------- mutations
SPECIALS = ["\r", "\r\n", "\0", "\x1b[2J", "\"", "'", ",", ":", "- ", "*a", "&a ", "[", "{", "]", "}", "#",
            "!!python/object/apply:os.system ['true']", "\t", "\u202e", "\ufeff", "\udcff", "\\", "%", "?"]


def _text(data: bytes) -> str:
    return data.decode("utf-8", "surrogateescape")


def _bytes(text: str) -> bytes:
    return text.encode("utf-8", "surrogateescape")


def m_flip(rng, d):
    if not d:
        return d, EITHER
    i = rng.randrange(len(d))
    return d[:i] + bytes([rng.randrange(256)]) + d[i + 1:], EITHER


def m_insert(rng, d):
    i = rng.randrange(len(d) + 1)
    return d[:i] + _bytes(rng.choice(SPECIALS)) + d[i:], EITHER


def m_delete(rng, d):
    if not d:
        return d, EITHER
    i = rng.randrange(len(d))
    return d[:i] + d[i + rng.randint(1, 20):], EITHER


def m_truncate(rng, d):
    return d[:rng.randrange(len(d) + 1)], EITHER


def m_dup_line(rng, d):
    lines = d.split(b"\n")
    i = rng.randrange(len(lines))
    lines.insert(i, lines[i])
    return b"\n".join(lines), EITHER


def m_crlf(rng, d):
    return d.replace(b"\n", b"\r\n"), VALID


def m_cr_only(rng, d):
    return d.replace(b"\n", b"\r"), EITHER  # valid for CSV; YAML reads CR as a line break too


def m_bom(rng, d):
    return b"\xef\xbb\xbf" + d, VALID


def m_bad_utf8(rng, d):
    i = rng.randrange(len(d) + 1)
    return d[:i] + rng.choice([b"\xff", b"\xc3", b"\xed\xa0\x80", b"\xf8\x88\x80\x80\x80"]) + d[i:], INVALID


def m_nul(rng, d):
    i = rng.randrange(len(d) + 1)
    return d[:i] + b"\0" + d[i:], INVALID


def m_huge_field(rng, d):
    i = d.find(b",") if b"," in d else 0
    return d[:i] + b"x" * rng.choice([131_073, 300_000, 2_000_000]) + d[i:], EITHER


def m_empty(rng, d):
    return b"", INVALID


def m_binary(rng, d):
    return bytes(rng.randrange(256) for _ in range(rng.randint(1, 400))), INVALID


GENERIC = [m_flip, m_insert, m_delete, m_truncate, m_dup_line, m_crlf, m_cr_only, m_bom, m_bad_utf8, m_nul,
           m_huge_field, m_empty, m_binary]


def y_alias(rng, d):
    t = _text(d)
    return _bytes("x_anchor: &a [tea]\n" + t + ("\n" if not t.endswith("\n") else "") + "y_alias: *a\n"), INVALID


def y_self_ref(rng, d):
    return _bytes(_text(d) + "\nloop: &r {x: *r}\n"), INVALID


def y_laughs(rng, d):
    n = rng.randint(5, 12)
    text = "a0: &a0 [x, x, x, x, x, x, x, x, x]\n" + "".join(
        f"a{i}: &a{i} [" + ", ".join([f"*a{i - 1}"] * 9) + "]\n" for i in range(1, n))
    return _bytes(text if rng.random() < 0.5 else _text(d) + "\n" + text), INVALID


def y_deep(rng, d):
    depth = rng.choice([70, 300, 1000, 5000, 100_000])
    return _bytes("k: " + "[" * depth + "]" * depth + "\n" if rng.random() < 0.5
                  else "k:\n" + "".join("  " * i + f"k{i}:\n" for i in range(min(depth, 400)))), INVALID


def y_dup_key(rng, d):
    lines = [l for l in _text(d).split("\n") if l and not l.startswith((" ", "-", "#"))]
    if not lines:
        return _bytes("a: 1\na: 2\n"), INVALID
    return _bytes(_text(d) + "\n" + rng.choice(lines) + "\n"), INVALID


def y_misspelt(rng, d):
    return _bytes(_text(d) + "\n" + rng.choice(["wrold: {shelves: 3}", "sed: 3", "obejcts: {}", "tre: {}",
                                                "colur: [1, 0, 0]", "viwes: {}"]) + "\n"), EITHER


def y_nonscalar_key(rng, d):
    return _bytes("? [a, b]\n: 1\n" + _text(d)), INVALID


def y_tag(rng, d):
    return _bytes(_text(d).replace(": ", ": !!python/object/apply:os.system ['true'] ", 1)), INVALID


def y_multi_doc(rng, d):
    return _bytes(_text(d) + "\n---\n" + _text(d)), INVALID


YAML = [y_alias, y_self_ref, y_laughs, y_deep, y_dup_key, y_misspelt, y_nonscalar_key, y_tag, y_multi_doc]

BAD_NUMBERS = [".nan", ".inf", "-.inf", "-1", "1e309", "0", "-0.0", "1" + "0" * 40, "1e-320", "3.5", "true", "'7'"]
BAD_JSON_NUMBERS = ["NaN", "Infinity", "-Infinity", "-1", "1e309", "1" + "0" * 5000, "0", "1e-400", "true", '"3"']


def v_number(rng, d):
    """Replace one number in the file by a hostile one."""
    import re

    t = _text(d)
    spots = [m.span() for m in re.finditer(r"(?<![\w.])-?\d+(\.\d+)?(?![\w.])", t)]
    if not spots:
        return d, EITHER
    a, b = rng.choice(spots)
    return _bytes(t[:a] + rng.choice(BAD_NUMBERS) + t[b:]), EITHER


def v_name(rng, d):
    """Respell one name: case, NFD, spaces, controls, or an escape sequence."""
    t = _text(d)
    names = [n for n in OBJECTS + ["olive oil", "Olive Oil"] if n in t]
    if not names:
        return d, EITHER
    n = rng.choice(names)
    how = rng.randrange(5)
    new = [n.upper(), " " + n + " ", n + "\u0301", n + "\x1b[31m", n[:1] + "\u202e" + n[1:]][how]
    i = t.find(n)
    t2 = t[:i] + new + t[i + len(n):]
    return _bytes(t2), (EITHER if how in (0, 1, 2) else INVALID)


VALUES = [v_number, v_name]


def j_constant(rng, d):
    import re

    t = _text(d)
    spots = [m.span() for m in re.finditer(r"-?\d+(\.\d+)?([eE][-+]?\d+)?", t)]
    a, b = rng.choice(spots)
    return _bytes(t[:a] + rng.choice(BAD_JSON_NUMBERS) + t[b:]), EITHER


def j_deep(rng, d):
    depth = rng.choice([100, 1000, 10_000, 200_000])
    return _bytes("[" * depth + "]" * depth), INVALID


def j_field(rng, d):
    doc = json.loads(d)
    key = rng.choice(sorted(doc))
    how = rng.randrange(6)
    if how == 0:
        del doc[key]
    elif how == 1:
        doc[key] = rng.choice([None, [], {}, "x", -1, [[1, 2]], 1e308])
    elif how == 2:
        doc[key + rng.choice(["x", "_", "s"])] = doc[key]
    elif how == 3 and doc.get("pairs"):
        doc["pairs"].append(doc["pairs"][0][::-1])
    elif how == 4:
        doc["reg"] = rng.choice([-0.5, 1e308, 0])
    else:
        doc["pair_factors"] = doc["pair_factors"][:-1]
    text = json.dumps(doc)
    return _bytes(text), EITHER


def j_dup_key(rng, d):
    t = _text(d).rstrip().rstrip("}")
    return _bytes(t + ', "k": 5}'), INVALID


def j_nan_array(rng, d):
    doc = json.loads(d)
    arr = rng.choice(["pair_bias", "user_bias", "pair_factors", "user_factors"])
    text = json.dumps(doc)
    first = json.dumps(doc[arr])
    poisoned = first.replace(first.strip("[]").split(",")[0].strip("[] "), rng.choice(["NaN", "Infinity"]), 1)
    return _bytes(text.replace(first, poisoned, 1)), INVALID


JSON = [j_constant, j_deep, j_field, j_dup_key, j_nan_array]


def p_header(rng, d):
    t = _text(d)
    bad = rng.choice(['; tidyplan name tea = "unterminated', '; tidyplan name tea = "t\\u001b[2Jea"',
                      '; tidyplan name tea = 7', '; tidyplan name Tea! = "tea"', '; tidyplan name x = "a\\n(pick x)"',
                      '; tidyplan name olive_oil = "olive oil"\n; tidyplan name olive_oil = "Olive Oil"'])
    return _bytes(bad + "\n" + t), INVALID


def p_domain(rng, d):
    t = _text(d)
    return _bytes(t.replace("(:domain tidy)", f"(:domain {rng.choice(['other', 'tidy-capacity', 'x'])})", 1)), INVALID


def p_parens(rng, d):
    t = _text(d)
    i = rng.randrange(len(t))
    return _bytes(t[:i] + rng.choice(["(", ")", "((((", "))", "(:goal", "?x"]) + t[i:]), EITHER


PDDL = [p_header, p_domain, p_parens]


# ------------------------------------------------------------------------------------------ the kinds
def kinds(f: dict[str, Path]):
    """kind -> (seed file, mutators, argv(case path, out dir))."""
    def out(o):
        return str(Path(o) / "out")

    return {
        "survey CSV (fit)": (f["survey"], GENERIC + VALUES + [m_cr_only] * 2,
                             lambda p, o: ["fit", p, "-o", out(o), "--max-iter", "60"]),
        "pairs CSV (predict)": (f["pairs"], GENERIC + VALUES,
                                lambda p, o: ["predict", str(f["model"]), "--probes", str(f["probes"]), "--pairs", p]),
        "probes CSV (predict)": (f["probes"], GENERIC + VALUES,
                                 lambda p, o: ["predict", str(f["model"]), "--probes", p, "--pairs", str(f["pairs"])]),
        "model JSON (predict)": (f["model"], GENERIC[:5] + [m_bad_utf8, m_nul, m_empty] + JSON * 3,
                                 lambda p, o: ["predict", p, "--probes", str(f["probes"]), "--pairs", str(f["pairs"])]),
        "arrangement YAML (arrange)": (f["arrangement"], GENERIC + YAML + VALUES,
                                       lambda p, o: ["arrange", str(f["model"]), "--arrangement", p]),
        "scene YAML (problem)": (f["scene"], GENERIC + YAML + VALUES,
                                 lambda p, o: ["problem", "--scene", p, "--assignment", str(f["assignment"]),
                                               "--domain", "tidy-capacity"]),
        "assignment YAML (problem)": (f["assignment"], GENERIC + YAML + VALUES,
                                      lambda p, o: ["problem", "--scene", str(f["scene"]), "--assignment", p]),
        "PDDL problem (plan)": (f["pddl"], GENERIC + PDDL * 3 + [v_name],
                                lambda p, o: ["plan", "tidy", p, "--timeout", "20", "--object-names"]),
        "simulator scene (perceive)": (f["simscene"], GENERIC + YAML + VALUES * 3,
                                       lambda p, o: ["perceive", p]),
        "catalog YAML (perceive)": (f["catalog"], GENERIC + YAML + VALUES * 2,
                                    lambda p, o: ["perceive", str(f["simscene-small"]), "--catalog", p]),
        "hierarchy YAML (place)": (f["hierarchy"], GENERIC + YAML + [v_name],
                                   lambda p, o: ["place", "--arrangement", str(f["place-arrangement"]),
                                                 "--objects", "tea,pasta", "--experts", f"yaml:{p}"]),
        "taxonomy (place)": (f["taxonomy"], GENERIC + [v_name],
                             lambda p, o: ["place", "--arrangement", str(f["place-arrangement"]),
                                           "--objects", "tea", "--experts", f"google:{p}"]),
    }


# Numeric options: (argv before the value, option, value, label); the survey etc. are valid.
def option_cases(f: dict[str, Path], rng: random.Random, n: int, work: Path):
    values = ["-1", "nan", "inf", "-inf", "0", "1e309", "100000000", "2000", "-0", "1.5", "abc", "", "9" * 30,
              "0x10", "1_000", "51", "50", "3"]
    specs = [
        (lambda v: ["fit", str(f["survey"]), "-o", str(work / "m.json"), "--max-iter", "30", "--seed", v], "--seed",
         lambda v: _whole(v) is not None and 0 <= _whole(v) < 2**32),
        (lambda v: ["fit", str(f["survey"]), "-o", str(work / "m.json"), "--max-iter", "30", "--reg", v], "--reg",
         lambda v: _finite_nonneg(v)),
        (lambda v: ["fit", str(f["survey"]), "-o", str(work / "m.json"), "--max-iter", "30", "--k", v], "--k",
         lambda v: _whole(v) is not None and 1 <= _whole(v) <= 50),
        (lambda v: ["fit", str(f["survey"]), "-o", str(work / "m.json"), "--max-iter", v], "--max-iter",
         lambda v: _whole(v) is not None and 1 <= _whole(v) <= 2000),
        (lambda v: ["plan", "tidy", str(f["pddl"]), "--timeout", v], "--timeout",
         lambda v: _finite_nonneg(v) and float(v) > 0 and float(v) <= 86400),
        (lambda v: ["episode", "--seed", v, "--objects", "0"], "--seed", lambda v: False),
        (lambda v: ["episode", "--max-replans", v, "--objects", "0"], "--max-replans", lambda v: False),
        (lambda v: ["perceive", "--arrangement", str(f["arrangement"]), "--seed", v, "--views", "nope"], "--seed",
         lambda v: False),
    ]
    out = []
    for _ in range(n):
        make, option, ok = rng.choice(specs)
        v = rng.choice(values)
        if option == "--max-iter" and (_whole(v) or 0) > 2000:
            v = "2000"
        out.append((make(v), VALID if ok(v) else INVALID, f"{option} {v!r}"))
    return out


def _whole(v: str) -> int | None:
    """The int `v` spells in Python's grammar (underscores between digits allowed, as argparse's int), or None."""
    try:
        return int(v, 10)
    except ValueError:
        return None


def _finite_nonneg(v: str) -> bool:
    import math

    try:
        x = float(v)
    except ValueError:
        return False
    return math.isfinite(x) and x >= 0


# ------------------------------------------------------------------------------------------ the runner
def run_case(argv: list[str], timeout: float, workdir: Path) -> dict:
    """Fork, run `tidyplan argv` in the child's own process group, and classify what came back."""
    out_path, err_path = workdir / "stdout", workdir / "stderr"
    start = time.perf_counter()
    pid = os.fork()
    if pid == 0:  # child
        code = 70
        try:
            os.setpgid(0, 0)
            os.chdir(workdir)
            fd_out = os.open(out_path, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o600)
            fd_err = os.open(err_path, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o600)
            os.dup2(fd_out, 1)
            os.dup2(fd_err, 2)
            sys.stdout = open(1, "w", closefd=False)
            sys.stderr = open(2, "w", closefd=False)
            from tidyplan.cli import main

            try:
                code = int(main(argv) or 0)
            except SystemExit as exc:
                code = exc.code if isinstance(exc.code, int) else (0 if exc.code is None else 1)
            except BaseException:  # noqa: BLE001 - what the user would see: a traceback
                traceback.print_exc()
                code = 1
            sys.stdout.flush()
            sys.stderr.flush()
        finally:
            os._exit(code)
    deadline = start + timeout
    status = None
    while time.perf_counter() < deadline:
        done, status = os.waitpid(pid, os.WNOHANG)
        if done:
            break
        time.sleep(0.02)
    else:
        status = None
    hung = status is None
    if hung:
        with _suppress():
            os.killpg(pid, signal.SIGKILL)
        os.waitpid(pid, 0)
    else:
        with _suppress():
            os.killpg(pid, signal.SIGKILL)  # anything the command left running in its group
    seconds = time.perf_counter() - start
    stdout = out_path.read_text(errors="replace") if out_path.exists() else ""
    stderr = err_path.read_text(errors="replace") if err_path.exists() else ""
    if hung:
        return {"outcome": "hang", "code": None, "stderr": stderr[-400:], "seconds": seconds}
    if os.WIFSIGNALED(status):
        return {"outcome": "crash", "code": -os.WTERMSIG(status), "stderr": stderr[-400:], "seconds": seconds}
    code = os.WEXITSTATUS(status)
    return {"outcome": None, "code": code, "stdout": stdout[-2000:], "stderr": _ends(stderr), "seconds": seconds}


def _ends(text: str, keep: int = 3000) -> str:
    return text if len(text) <= 2 * keep else text[:keep] + "\n[...]\n" + text[-keep:]


class _suppress:
    def __enter__(self):
        return self

    def __exit__(self, *exc):
        return exc[0] is not None and issubclass(exc[0], (ProcessLookupError, PermissionError, ChildProcessError))


def classify(result: dict, label: str) -> str:
    if result["outcome"]:
        return result["outcome"]
    err = result["stderr"]
    if "Traceback (most recent call last)" in err:
        return "traceback"
    if result["code"] == 0:
        if label == INVALID:
            return "wrong-accept"
        if re.search(r"\bnan\b", result["stdout"].lower()):
            return "wrong-accept"  # an answer holding nan is a wrong result, whatever the input
        return "accepted"
    lines = [l for l in err.strip().splitlines() if l.strip()]
    if len(lines) == 1 and lines[0].startswith("tidyplan "):  # a verb's own one-line refusal (place, perceive)
        return "wrong-reject" if label == VALID else "clean"
    errors = [l for l in lines if ": error: " in l]
    usage_only = all(l.startswith(("usage:", " ")) or ": error: " in l for l in lines)
    if len(errors) == 1 and lines[-1] == errors[0] and (len(lines) == 1 or usage_only):
        return "wrong-reject" if label == VALID else "clean"
    if any(l.startswith(("warning", "tidyplan", ";")) for l in lines) and len(errors) == 1:
        return "wrong-reject" if label == VALID else "clean"  # a warning line before the one error
    return "unclean"


def _apply(mutate, rng, data: bytes):
    """`mutate(rng, data)`; a structural mutator that cannot apply (the data is no longer JSON, say) inserts
    a special piece instead."""
    try:
        return mutate(rng, data)
    except (ValueError, TypeError, KeyError, IndexError, AttributeError, RecursionError):
        return m_insert(rng, data)


def special_paths(work: Path) -> list[tuple[str, str]]:
    folder = work / "a-folder"
    folder.mkdir(exist_ok=True)
    fifo = work / "a-fifo"
    if not fifo.exists():
        os.mkfifo(fifo)
    return [("folder", str(folder)), ("/dev/zero", "/dev/zero"), ("missing", str(work / "missing.txt")),
            ("fifo without writer", str(fifo)), ("/dev/null", "/dev/null")]


EMPTY_LIKE = ("/dev/null", "fifo without writer")  # read as an empty file: valid where an empty file is


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=2100, help="cases in all (default 2100)")
    ap.add_argument("--seed", type=int, default=7, help="corpus seed (default 7; the tests' corpus is separate)")
    ap.add_argument("--timeout", type=float, default=60.0, help="seconds before a case counts as hung")
    ap.add_argument("--jobs", type=int, default=2, help="cases run at once (default 2)")
    ap.add_argument("--only", default=None, help="run only kinds whose name contains this")
    ap.add_argument("--out", default=str(ROOT / "bench" / "results" / "hostile.json"))
    args = ap.parse_args()

    # Import the heavy parts once, before forking, so each child starts in milliseconds.
    import cv2  # noqa: F401
    import numpy  # noqa: F401
    import pybullet  # noqa: F401
    import unified_planning.io  # noqa: F401
    import yaml  # noqa: F401

    import tidyplan.cli  # noqa: F401
    import tidyplan.planning  # noqa: F401
    import tidyplan.preferences  # noqa: F401

    rng = random.Random(args.seed)
    base = Path(tempfile.mkdtemp(prefix="tidyplan-hostile-"))
    os.environ["XDG_CACHE_HOME"] = str(base / "cache")
    files = seed_files(base)
    table = kinds(files)
    if args.only:
        table = {k: v for k, v in table.items() if args.only in k}
    n_options = 0 if args.only else max(args.n // 9, 1)
    per_kind = (args.n - n_options) // max(len(table), 1)
    cases = []  # (kind, argv, label, what)
    corpus = base / "corpus"
    corpus.mkdir()
    specials = special_paths(base)
    for kind, (seed_file, mutators, argv_for) in table.items():
        data = seed_file.read_bytes()
        for i in range(per_kind):
            if i < len(specials):
                what, path = specials[i]
                label = EITHER if what in EMPTY_LIKE else INVALID
            else:
                mutate = rng.choice(mutators)
                mutated, label = _apply(mutate, rng, data)
                if rng.random() < 0.25:  # a second mutation on top of a quarter of them
                    mutated, second = _apply(rng.choice(mutators), rng, mutated)
                    label = INVALID if INVALID in (label, second) else (VALID if label == second == VALID else EITHER)
                what = mutate.__name__
                path = corpus / f"{len(cases):05d}{seed_file.suffix}"
                path.write_bytes(mutated)
            cases.append((kind, argv_for(str(path), str(corpus)), label, what))
    for argv, label, what in option_cases(files, rng, n_options, base):
        cases.append(("numeric options", argv, label, what))

    counts: dict[str, collections.Counter] = collections.defaultdict(collections.Counter)
    examples: dict[str, list] = collections.defaultdict(list)
    started = time.perf_counter()
    # A simple pool: each case forks its own child; at most --jobs at once (threads only wait).
    from concurrent.futures import ThreadPoolExecutor

    def one(index_case):
        index, (kind, argv, label, what) = index_case
        work = base / "runs" / f"{index:05d}"
        work.mkdir(parents=True)
        result = run_case(argv, args.timeout, work)
        return kind, argv, label, what, result

    with ThreadPoolExecutor(max_workers=args.jobs) as pool:
        for done, (kind, argv, label, what, result) in enumerate(pool.map(one, enumerate(cases)), start=1):
            outcome = classify(result, label)
            counts[kind][outcome] += 1
            counts[kind]["n"] += 1
            if outcome not in ("clean", "accepted") and len(examples[f"{kind}: {outcome}"]) < 5:
                examples[f"{kind}: {outcome}"].append({"what": what, "label": label, "argv": argv,
                                                       "code": result.get("code"),
                                                       "stderr": result.get("stderr", "")[-600:]})
            if done % 100 == 0:
                print(f"  {done}/{len(cases)} cases, {time.perf_counter() - started:.0f} s", file=sys.stderr, flush=True)
    columns = ["n", "clean", "accepted", "wrong-accept", "wrong-reject", "traceback", "unclean", "hang", "crash"]
    total = collections.Counter()
    print(f"\nhostile-input corpus: seed {args.seed}, {len(cases)} cases, {time.perf_counter() - started:.0f} s, "
          f"load average {os.getloadavg()[0]:.1f}")
    print("| kind | " + " | ".join(columns) + " |")
    print("|---|" + "---:|" * len(columns))
    for kind, c in counts.items():
        total.update(c)
        print(f"| {kind} | " + " | ".join(str(c[k]) for k in columns) + " |")
    print("| **all** | " + " | ".join(f"**{total[k]}**" for k in columns) + " |")
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps({"seed": args.seed, "n": len(cases), "counts": {k: dict(v) for k, v in counts.items()},
                               "total": dict(total), "examples": examples}, indent=1) + "\n")
    print(f"\nexamples of every other outcome: {out}")
    return 0 if all(total[k] == 0 for k in ("traceback", "hang", "crash", "unclean")) else 1


if __name__ == "__main__":
    sys.exit(main())
