"""Every output goes through the one atomic writer: unwritable places are named one-line errors (exit 5),
the command's inputs are never replaced, modes are kept, and no temporary sibling outlives a signal."""

import contextlib
import os
import signal
import stat
import subprocess
import sys
import textwrap
import time
import uuid

import pytest
from children import sigint_as_in_a_terminal

from tidyplan.atomic import atomic_open, atomic_write_text, ensure_folder, note_input, forget_inputs
from tidyplan.cli import main
from tidyplan.errors import OutputError, printable


def _survey(tmp_path):
    path = tmp_path / "s.csv"
    path.write_text("user,object_a,object_b,rating\n"
                    + "".join(f"u{u},tea,coffee,{r}\nu{u},tea,jam,{1 - r}\nu{u},coffee,jam,0.5\n"
                              for u, r in enumerate([0, 1, 1, 0, 1])))
    return path


def _siblings(folder):
    return sorted(p.name for p in folder.iterdir() if p.name.endswith(".tmp"))


@contextlib.contextmanager
def _tmpfs(folder, options):
    """A real tmpfs mounted on `folder` (root only; the test is skipped where mounting is not allowed)."""
    folder.mkdir()
    done = subprocess.run(["mount", "-t", "tmpfs", "-o", options, "tmpfs", str(folder)], capture_output=True)
    if done.returncode != 0:
        pytest.skip(f"cannot mount a tmpfs here: {done.stderr.decode().strip()}")
    try:
        yield folder
    finally:
        subprocess.run(["umount", str(folder)], check=False)


def test_output_that_is_a_folder_device_fifo_or_socket_is_refused(tmp_path):
    (tmp_path / "d").mkdir()
    os.mkfifo(tmp_path / "fifo")
    for target, what in [(tmp_path / "d", "a folder"), ("/dev/null", "a character device"),
                         (tmp_path / "fifo", "a FIFO")]:
        with pytest.raises(OutputError, match=what) as exc:
            atomic_write_text(target, "x")
        assert str(target) in str(exc.value) and "\n" not in str(exc.value)
    assert stat.S_ISCHR(os.stat("/dev/null").st_mode)  # still the device, even when we run as root
    assert stat.S_ISFIFO(os.stat(tmp_path / "fifo").st_mode)
    assert _siblings(tmp_path) == []


def test_parent_that_is_a_file_is_refused(tmp_path):
    (tmp_path / "f").write_text("keep")
    with pytest.raises(OutputError, match=r"f is a file, not a folder"):
        atomic_write_text(tmp_path / "f" / "out.json", "x")
    with pytest.raises(OutputError, match=r"f is a file, not a folder"):
        atomic_write_text(tmp_path / "f" / "deeper" / "out.json", "x")
    with pytest.raises(OutputError, match="--out .*: is a file, not a folder"):
        ensure_folder(tmp_path / "f", "--out")
    assert (tmp_path / "f").read_text() == "keep"


def test_long_names_fit_and_too_long_names_are_named(tmp_path):
    name = "m" * 250 + ".json"  # 255 bytes: the longest name; the temporary sibling must still fit
    atomic_write_text(tmp_path / name, "ok")
    assert (tmp_path / name).read_text() == "ok" and _siblings(tmp_path) == []
    name = "é" * 126 + ".json"  # 257 bytes in UTF-8 although only 131 characters
    with pytest.raises(OutputError, match="file name is 257 bytes, longer than the 255"):
        atomic_write_text(tmp_path / name, "x")


def test_an_existing_file_keeps_its_mode_and_a_symlink_stays_a_link(tmp_path):
    secret = tmp_path / "secret.json"
    secret.write_text("old")
    secret.chmod(0o600)
    atomic_write_text(secret, "new")
    assert secret.read_text() == "new" and stat.S_IMODE(secret.stat().st_mode) == 0o600
    link = tmp_path / "link.json"
    link.symlink_to(secret.name)
    atomic_write_text(link, "via link")
    assert link.is_symlink() and secret.read_text() == "via link"
    assert stat.S_IMODE(secret.stat().st_mode) == 0o600


def test_an_input_is_never_replaced_by_an_output(tmp_path, capsys):
    survey = _survey(tmp_path)
    before = survey.read_bytes()
    assert main(["fit", str(survey), "-o", str(survey)]) == 5
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "one of this command's inputs" in err and str(survey) in err
    assert survey.read_bytes() == before
    # the same file through another name (a hard link) is the same input
    alias = tmp_path / "alias.csv"
    os.link(survey, alias)
    assert main(["fit", str(survey), "-o", str(alias)]) == 5
    assert survey.read_bytes() == before
    # the registry is per command: a later command may write the file
    assert main(["fit", str(survey), "-o", str(tmp_path / "m.json")]) == 0
    note_input(survey)
    with pytest.raises(OutputError, match="inputs"):
        atomic_write_text(survey, "x")
    forget_inputs()


def test_read_only_and_full_file_systems_are_named_errors(tmp_path, capsys):
    survey = _survey(tmp_path)
    with _tmpfs(tmp_path / "ro", "ro,size=1m") as ro:
        assert main(["fit", str(survey), "-o", str(ro / "m.json")]) == 5
        assert "Read-only file system" in capsys.readouterr().err
    with _tmpfs(tmp_path / "full", "size=8k") as full:
        (full / "m.json").write_text("old")
        with pytest.raises(OutputError, match="No space left on device .the old file is unchanged"):
            atomic_write_text(full / "m.json", "x" * 200_000)
        assert (full / "m.json").read_text() == "old" and _siblings(full) == []


def test_a_file_size_limit_is_a_named_error_not_a_traceback(tmp_path):
    # RLIMIT_FSIZE makes write() fail with EFBIG (Python ignores SIGXFSZ): a full disk without root.
    code = textwrap.dedent(f"""
        import resource, sys
        resource.setrlimit(resource.RLIMIT_FSIZE, (4096, 4096))
        from tidyplan.atomic import atomic_write_text
        from tidyplan.errors import OutputError
        try:
            atomic_write_text({str(tmp_path / 'big.txt')!r}, "x" * 100_000)
        except OutputError as exc:
            print(exc)
    """)
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert done.returncode == 0, done.stderr
    assert "big.txt: cannot write: File too large" in done.stdout
    assert list(tmp_path.iterdir()) == []


def test_episode_out_and_cache_that_are_files_fail_before_any_work(tmp_path, capsys):
    f = tmp_path / "file"
    f.write_text("keep")
    assert main(["episode", "--out", str(f), "--no-images"]) == 5
    assert f"--out {f}: is a file, not a folder" in capsys.readouterr().err
    assert main(["episode", "--cache", str(f / "sub"), "--no-images"]) == 5
    assert f"is a file, not a folder" in capsys.readouterr().err
    assert f.read_text() == "keep"


SLOW_WRITER = textwrap.dedent("""
    import sys, time
    from tidyplan.atomic import atomic_open
    from tidyplan.signals import termination_raises
    target = sys.argv[1]
    with termination_raises():
        try:
            with atomic_open(target) as fh:
                fh.write("new-half")
                fh.flush()
                print("writing", flush=True)
                time.sleep(60)
        except KeyboardInterrupt as exc:
            print("stopped by", exc, flush=True)
            sys.exit(getattr(exc, "exit_code", 130))
""")


@pytest.mark.parametrize("sig", [signal.SIGTERM, signal.SIGHUP, signal.SIGINT])
def test_a_signal_mid_write_leaves_the_old_file_and_no_temporary_sibling(tmp_path, sig):
    target = tmp_path / "model.json"
    target.write_text("old")
    proc = subprocess.Popen([sys.executable, "-c", SLOW_WRITER, str(target)], stdout=subprocess.PIPE, text=True,
                            preexec_fn=sigint_as_in_a_terminal)
    assert proc.stdout.readline() == "writing\n"
    assert len(_siblings(tmp_path)) == 1  # the write is under way
    proc.send_signal(sig)
    out, _ = proc.communicate(timeout=30)
    assert proc.returncode == 128 + sig and "stopped by" in out
    assert target.read_text() == "old" and _siblings(tmp_path) == []


SWALLOWING_LIBRARY = textwrap.dedent("""
    import ctypes, os, signal, sys
    from tidyplan.atomic import atomic_write_text
    from tidyplan.preferences.blas import single_threaded_blas
    from tidyplan.signals import termination_raises
    dropped = []
    sys.unraisablehook = lambda u: dropped.append(type(u.exc_value).__name__)

    @ctypes.CFUNCTYPE(ctypes.c_int)
    def callback():  # as threadpoolctl's, listing the loaded libraries
        os.kill(os.getpid(), {sig})
        for _ in range(10000):  # the handler runs in here, and ctypes drops what it raises
            pass
        return 0

    with termination_raises():
        try:
            callback()
            print("dropped", *dropped, flush=True)
            {then}
            print("went on", flush=True)
        except KeyboardInterrupt as exc:
            print("stopped by", type(exc).__name__, flush=True)
            sys.exit(getattr(exc, "exit_code", 130))
""")


@pytest.mark.parametrize("then", ["atomic_write_text(sys.argv[1], 'new')",
                                  "with single_threaded_blas(): pass"], ids=["write", "limit-blas"])
@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM], ids=["SIGINT", "SIGTERM"])
def test_a_signal_a_library_swallowed_still_stops_the_work_before_the_write(tmp_path, sig, then):
    target = tmp_path / "model.json"
    target.write_text("old")
    proc = subprocess.run([sys.executable, "-c", SWALLOWING_LIBRARY.format(sig=int(sig), then=then), str(target)],
                          capture_output=True, text=True, timeout=60, preexec_fn=sigint_as_in_a_terminal)
    name = "KeyboardInterrupt" if sig == signal.SIGINT else "Terminated"
    assert proc.stdout.splitlines() == [f"dropped {name}", f"stopped by {name}"], proc.stdout + proc.stderr
    assert proc.returncode == 128 + sig
    assert target.read_text() == "old" and _siblings(tmp_path) == []

def test_fit_writes_and_refuses_in_the_same_cli_run(tmp_path, capsys):
    survey = _survey(tmp_path)
    out = tmp_path / "out" / "model.json"
    assert main(["fit", str(survey), "-o", str(out)]) == 0
    out.chmod(0o640)
    assert main(["fit", str(survey), "-o", str(out)]) == 0
    assert stat.S_IMODE(out.stat().st_mode) == 0o640
    assert main(["fit", str(survey), "-o", str(tmp_path)]) == 5
    assert "is a folder" in capsys.readouterr().err


def test_any_output_path_is_written_or_refused_with_a_named_error(tmp_path_factory):
    hypothesis = pytest.importorskip("hypothesis")
    st = hypothesis.strategies

    names = st.text(st.characters(blacklist_categories=("Cs",), blacklist_characters="\x00/"), min_size=1, max_size=300)

    @hypothesis.settings(max_examples=150, deadline=2000, database=None)
    @hypothesis.given(name=names, kind=st.sampled_from(["none", "file", "folder", "fifo", "link", "parent-file"]))
    @hypothesis.example(name=".tmp", kind="none")  # a target named like a temporary file (once failed CI-style)
    @hypothesis.example(name="report.json.tmp", kind="file")
    def check(name, kind):
        root = tmp_path_factory.mktemp("out")
        path = root / name
        try:
            if kind == "file":
                path.write_text("old")
            elif kind == "folder":
                path.mkdir()
            elif kind == "fifo":
                os.mkfifo(path)
            elif kind == "link":
                (root / "real").write_text("old")
                path.symlink_to("real")
            elif kind == "parent-file":
                path.write_text("old")
                path = path / "x.json"
        except OSError:  # a name the file system itself refuses: the writer must refuse it too
            kind = "none"
        try:
            atomic_write_text(path, "new")
        except OutputError as exc:
            assert "\n" not in str(exc) and printable(str(path)) in str(exc)
            assert kind in ("folder", "fifo", "parent-file") or len(os.fsencode(path.name)) > 255 \
                or name in (".", "..")
        else:
            assert kind in ("none", "file", "link") and path.read_text() == "new"
        # no temporary file left behind (a target that is itself called "x.tmp" is no leftover)
        assert [p for p in root.iterdir() if p.name.endswith(".tmp") and p != path] == []

    check()


def test_an_unfinished_episode_folder_is_marked_and_a_rerun_clears_it(tmp_path):
    from tidyplan.episode import INCOMPLETE, prepare_out

    out = tmp_path / "ep"
    out.mkdir()
    for name in (INCOMPLETE, "problem.pddl", "plan.txt", "before.png"):
        (out / name).write_text("from the interrupted run")
    prepare_out(out, force=False)  # no --force needed: the marker says the folder is no result
    assert list(out.iterdir()) == []
    (out / INCOMPLETE).write_text("x")
    (out / "notes.txt").write_text("the user's")
    with pytest.raises(Exception, match="no episode wrote"):  # still never deletes what is not ours
        prepare_out(out, force=False)
    assert (out / "notes.txt").read_text() == "the user's"
