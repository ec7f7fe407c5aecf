"""The episode's HTML report and the index page, opened in a real headless Chromium; the episode's video."""

import json
import os
import shutil
from html.parser import HTMLParser

import pytest

from tidyplan.cli import main
from tidyplan.episode import choose_table_objects
from tidyplan.scenarios import load_scenario

CHROMIUM = shutil.which("chromium") or ("/usr/bin/chromium" if os.path.exists("/usr/bin/chromium") else None)
# The flags a headless Chromium needs on this closed network, as root (see the README's test section).
CHROMIUM_ARGS = ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                 "--disable-background-networking", "--disable-component-update", "--disable-sync"]


@pytest.fixture(scope="module")
def episode(tmp_path_factory):
    """One real episode (2 objects, the first grasp of one slips, so it re-plans) with images and video."""
    base = tmp_path_factory.mktemp("episode")
    out = base / "run"
    victim = choose_table_objects(load_scenario("groceries").arrangements[3], 2, 1)[0]
    code = main(["episode", "--user", "3", "--seed", "1", "--objects", "2", "--out", str(out), "--slip", victim,
                 "--cache", str(base / "cache"), "--video", str(out / "run.mp4")])
    assert code == 0
    return out, victim


class _Tags(HTMLParser):
    def __init__(self):
        super().__init__()
        self.tags = []

    def handle_starttag(self, tag, attrs):
        self.tags.append((tag, dict(attrs)))


def test_the_report_says_what_happened_to_each_object(episode):
    out, victim = episode
    doc = json.loads((out / "report.json").read_text())
    html = (out / "report.html").read_text()
    parser = _Tags()
    parser.feed(html)
    rows = [a for t, a in parser.tags if t == "tr" and "data-object" in a]
    assert sorted(r["data-object"] for r in rows) == sorted(doc["table_objects"])
    # every image is embedded: the page stands alone
    srcs = [a["src"] for t, a in parser.tags if t == "img"]
    assert srcs and all(s.startswith("data:image/png;base64,") for s in srcs)
    assert "re-planned because pick " + victim in html and "slipped" in html
    for stage in ("perceive", "plan", "execute"):
        assert stage in doc["timings_s"]
    # each object is located in the labelled before render of the table camera
    labels = doc["renders"]["before"]["table"]["labels"]
    assert set(doc["table_objects"]) <= set(labels)


def test_the_report_opens_in_chromium_with_its_elements(episode, tmp_path):
    if CHROMIUM is None:
        pytest.skip("Debian's chromium is not installed (`make install` installs it as root)")
    sync_api = pytest.importorskip("playwright.sync_api", reason="playwright (a dev dependency) is not installed")
    out, victim = episode
    with sync_api.sync_playwright() as pw:
        browser = pw.chromium.launch_persistent_context(
            str(tmp_path / "profile"), executable_path=CHROMIUM, headless=True, args=CHROMIUM_ARGS,
            viewport={"width": 1280, "height": 900})
        try:
            page = browser.new_page()
            page.goto((out / "report.html").as_uri())
            assert page.title().startswith("episode: groceries participant 3")
            assert page.locator("#verdict").inner_text().startswith("episode OK")
            # before and after renders loaded, with each moved object labelled in the table view
            loaded = page.eval_on_selector_all("#renders img", "els => els.map(e => e.complete && e.naturalWidth)")
            assert len(loaded) >= 4 and all(w > 0 for w in loaded)
            moved = page.locator("#view-table .render-before g.label.moved")
            assert moved.count() == 2
            assert page.locator("#objects tr[data-object]").count() == 2
            failed_step = page.locator("#plans tr.step.failed")
            assert failed_step.count() == 1 and victim in failed_step.inner_text()
            assert "slipped" in page.locator("#plans .replan").inner_text()
            assert page.locator("#cameras img").count() >= 2
            assert page.locator("#timings tr").count() >= 5
            assert page.locator("#video").count() == 1
            shot = tmp_path / "report.png"
            page.screenshot(path=str(shot), full_page=True)
            assert shot.stat().st_size > 50_000
            # the index page across episodes links each report and shows its plots
            assert main(["report", str(out), "-o", str(tmp_path / "index.html")]) == 0
            page.goto((tmp_path / "index.html").as_uri())
            assert page.locator("#episodes tr.ok").count() == 1
            assert page.locator("#plots img").count() == 3
            page.click("#episodes a")
            assert page.locator("#verdict").count() == 1
        finally:
            browser.close()


def test_the_video_keeps_a_steady_rate_of_simulated_time(episode):
    import imageio_ffmpeg

    out, _ = episode
    video = json.loads((out / "report.json").read_text())["video"]
    reader = imageio_ffmpeg.read_frames(str(out / "run.mp4"))
    meta = reader.__next__()
    frames = sum(1 for _ in reader)
    assert meta["fps"] == video["fps"] and tuple(meta["size"]) == (384, 288)
    assert frames == video["frames"]
    # one frame per speed/fps simulated seconds, plus the 1 s stills at the start and the end
    expected = video["simulated_s"] * video["fps"] / video["speed"] + 2 * video["fps"]
    assert abs(frames - expected) <= 2


def test_source_and_confidence_show_when_the_report_has_them(episode, tmp_path):
    from tidyplan.report import write_episode_report

    out, _ = episode
    doc = json.loads((out / "report.json").read_text())
    copy = tmp_path / "copy"
    shutil.copytree(out, copy)
    html_without = (copy / "report.html").read_text()
    assert "<th>confidence</th>" not in html_without
    doc["assignment"] = {o: {"container": c, "source": "collaborative model", "confidence": 0.8}
                         for o, c in doc["assignment"].items()}
    (copy / "report.json").write_text(json.dumps(doc))
    html = write_episode_report(copy).read_text()
    assert "<th>source</th>" in html and "<th>confidence</th>" in html and "80%" in html


def test_an_object_that_fell_over_in_its_place_is_a_failed_row(episode):
    from tidyplan.report.episode import object_rows

    out, _ = episode
    doc = json.loads((out / "report.json").read_text())
    name = doc["table_objects"][0]
    assert {r.name: r.status for r in object_rows(doc)}[name] != "failed"
    doc["scores"]["per_object"][name]["status"] = "fell over"  # in its place, lying over
    assert {r.name: r.status for r in object_rows(doc)}[name] == "failed"


def test_report_refuses_a_directory_without_report_json(tmp_path, capsys):
    assert main(["report", str(tmp_path)]) == 3
    assert "report.json" in capsys.readouterr().err


def test_gui_without_a_display_is_a_clear_error(tmp_path, capsys, monkeypatch):
    monkeypatch.delenv("DISPLAY", raising=False)
    assert main(["episode", "--gui", "--objects", "1", "--cache", str(tmp_path)]) == 3
    assert "--gui needs a display" in capsys.readouterr().err


def test_the_index_takes_an_episode_with_no_participant_to_score(episode, tmp_path):
    # an own-room episode (--scene) has no participant: its d and shelf count are null
    from tidyplan.report import write_index

    out, _ = episode
    room = tmp_path / "room"
    shutil.copytree(out, room)
    doc = json.loads((room / "report.json").read_text())
    doc["scores"].update(d=None, on_participant_shelf=None)
    (room / "report.json").write_text(json.dumps(doc))
    html = write_index([out, room], tmp_path / "index.html").read_text()
    assert html.count("<tr class=") >= 2 and "–" in html
