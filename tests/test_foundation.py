"""The foundation every stage builds on: CLI registry, error exit codes, atomic writes, import hygiene."""

import subprocess
import sys

import pytest

from tidyplan.atomic import atomic_open, atomic_write_text
from tidyplan.cli import VERBS, build_parser, main
from tidyplan.errors import InputError, TidyplanError


def test_every_registered_verb_has_help(capsys):
    parser = build_parser()
    for verb in VERBS:
        with pytest.raises(SystemExit) as exc:
            parser.parse_args([verb, "--help"])
        assert exc.value.code == 0
        assert verb in capsys.readouterr().out


def test_no_verb_prints_usage(capsys):
    assert main([]) == 0
    assert "usage: tidyplan" in capsys.readouterr().out


def test_input_error_names_file_and_line():
    err = InputError("unknown rating 'perhaps'", path="survey.csv", line=7)
    assert str(err) == "survey.csv:7: unknown rating 'perhaps'"
    assert isinstance(err, TidyplanError) and err.exit_code == 3


def test_atomic_write_leaves_old_file_on_failure(tmp_path):
    target = tmp_path / "model.json"
    atomic_write_text(target, "old")
    with pytest.raises(RuntimeError):
        with atomic_open(target) as fh:
            fh.write("half-")
            raise RuntimeError("crash mid-write")
    assert target.read_text() == "old"
    assert [p.name for p in tmp_path.iterdir()] == ["model.json"]


def test_atomic_write_gives_the_mode_open_would(tmp_path):
    import os

    mask = os.umask(0o022)
    try:
        atomic_write_text(tmp_path / "report.json", "{}")
    finally:
        os.umask(mask)
    assert (tmp_path / "report.json").stat().st_mode & 0o777 == 0o644


def test_preferences_and_planning_import_without_pybullet():
    code = (
        "import sys, tidyplan.preferences, tidyplan.planning, tidyplan.perception, tidyplan.cli;"
        "import tidyplan.cli as c; c.build_parser();"
        "assert 'pybullet' not in sys.modules, 'pybullet imported'"
    )
    subprocess.run([sys.executable, "-c", code], check=True)


def test_yaml_error_names_file_and_one_based_line():
    import yaml

    from tidyplan.errors import yaml_error

    with pytest.raises(yaml.YAMLError) as caught:
        yaml.safe_load("a: 1\nb: [2, 3\n")
    err = yaml_error(caught.value, "scene.yaml")
    assert isinstance(err, InputError)
    assert err.path == "scene.yaml" and err.line == 3
    assert str(err).startswith("scene.yaml:3: not valid YAML: expected ',' or ']'")


def test_main_builds_only_the_verb_it_runs():
    from tidyplan.cli import verb_of

    assert verb_of(["place", "--arrangement", "a.yaml"]) == "place"
    assert verb_of(["--plugin", "my.mod", "plan", "d", "p"]) == "plan"
    assert verb_of(["--plugin=my.mod", "fit"]) == "fit"
    assert verb_of(["--help"]) is None and verb_of([]) is None and verb_of(["nonsense"]) is None
    assert set(build_parser(["place"])._subparsers._group_actions[0].choices) == {"place"}
    code = ("import sys; from tidyplan.cli import main; main(['place', '--help'])")
    out = subprocess.run([sys.executable, "-c", code + "\n"], capture_output=True, text=True)
    assert out.returncode == 0 and "--arrangement" in out.stdout
    code = ("import sys; from tidyplan.cli import main\n"
            "try:\n    main(['place', '--help'])\nexcept SystemExit:\n    pass\n"
            "assert 'tidyplan.planning' not in sys.modules, 'place imported the planning code'")
    subprocess.run([sys.executable, "-c", code], check=True)
