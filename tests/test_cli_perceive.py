"""`tidyplan perceive`: what it prints for an arrangement is that arrangement; bad input is a clear error."""

import yaml

from tidyplan.cli import main


def test_perceive_an_arrangement_prints_it_back(tmp_path, capsys):
    arr = tmp_path / "arr.yaml"
    arr.write_text("shelf_1: [beans, corn]\nshelf_4: [olive oil, vinegar, garden gnome]\ntable: [tea]\n")
    out_file, images = tmp_path / "observed.yaml", tmp_path / "renders"
    assert main(["perceive", "--arrangement", str(arr), "--seed", "5", "-o", str(out_file),
                 "--save-images", str(images)]) == 0
    report = yaml.safe_load(capsys.readouterr().out)
    assert report["agrees_with_given"] is True
    assert report["arrangement"] == {"shelf_1": ["beans", "corn"], "shelf_4": ["garden gnome", "olive oil", "vinegar"]}
    assert report["table"] == ["tea"] and report["unseen"] == []
    assert yaml.safe_load(out_file.read_text()) == report["arrangement"]
    assert {p.name for p in images.iterdir()} >= {"shelves_1_3.png", "shelves_4_6.png", "table.png"}


def test_perceive_a_scene_file_with_chosen_views(tmp_path, capsys):
    scene = tmp_path / "scene.yaml"
    scene.write_text("robot: table\nseed: 2\nobjects:\n  olive oil: shelf_2\n  tuna: shelf_5\n  jam: table\n")
    assert main(["perceive", str(scene), "--views", "shelves_1_3"]) == 0
    report = yaml.safe_load(capsys.readouterr().out)
    assert report["arrangement"] == {"shelf_2": ["olive oil"]}
    assert sorted(report["unseen"]) == ["jam", "tuna"]  # not in that view: reported, not guessed
    assert main(["perceive", str(scene), "--views", "shelves_1_3", "--strict"]) == 20


def test_perceive_bad_input_is_a_clear_error(tmp_path, capsys):
    scene = tmp_path / "scene.yaml"
    scene.write_text("objects:\n  olive oil: shelf_2\n  tuna: cupboard\n")
    assert main(["perceive", str(scene)]) == 3
    assert "scene.yaml:3:" in capsys.readouterr().err
    scene.write_text("objects:\n  olive oil: shelf_2\n")
    assert main(["perceive", str(scene), "--views", "attic"]) == 3
    assert "attic" in capsys.readouterr().err
    assert main(["perceive"]) == 3


def test_the_shipped_example_scene_is_perceived_as_written(capsys):
    from pathlib import Path

    from tidyplan.execution.files import load_scene

    path = Path(__file__).resolve().parents[1] / "sim" / "scenes" / "groceries.yaml"
    truth = load_scene(path).arrangement()
    assert main(["perceive", str(path)]) == 0
    report = yaml.safe_load(capsys.readouterr().out)
    assert report["arrangement"] == {k: v for k, v in truth.items() if k != "table"}
    assert report["table"] == truth["table"]
