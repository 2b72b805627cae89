"""Hostile round 3 (issue 24), batch, Dask and outputs: the reproducers of
`../shared/qa/hostile-round3.md` T4, T5, H2, H3, O1, O2, O4, P1, P3, P4, M7, M8.

Each runs the reproducer's input and checks the contract: one line on stderr naming the option
or file and what was expected, exit 2, no traceback, no partial or stray file.
"""

from __future__ import annotations

import os
import signal
import socket
import subprocess
import sys
import time
import urllib.error
import urllib.request
from pathlib import Path

import pytest

pytest.importorskip("distributed", reason="the dask extra is not installed")
pytest.importorskip("pyarrow", reason="the dask extra is not installed")

from hyperarc.batch import plan_batch, product_paths, read_results
from hyperarc.errors import HyperarcError, InputError, OutputError
from hyperarc.fileio.output import write_all_with, write_text_atomically
from hyperarc.limits import max_local_workers
from hyperarc.parallel import WORKER_DIED, dask_client, run_tasks

ROOT = Path(__file__).resolve().parents[2]
SATELLITE = ROOT / "examples/satellite.yaml"
MOLD = ROOT.parent / "shared/data/aplan-benchmark/004_shear_mold"
# A product that keeps a worker busy and growing: loose parts, all in contact. The
# reproducers' 24 parts are refused by the memory budget in about a second now (H5), so the
# tests that kill or interrupt a busy worker use 22: half a minute of waves past 300 MB,
# then the budget's refusal.
BOMB = "name: t\nparts: [{}]\nall_in_contact: true\n".format(",".join(f"P{k}" for k in range(22)))
WORKERS_1 = ("--workers", "1")
WORKERS_2 = ("--out", "r.parquet", "--workers", "2")


def hyperarc(*args: object, **kwargs) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "hyperarc", *map(str, args)],
        capture_output=True,
        text=True,
        check=False,
        **kwargs,
    )


# ------------------------------------------------------------------ folder walks (H3, O2, O1)


def loop_family(tmp_path: Path) -> Path:
    """H3: ``mkdir -p fam/sub; cp satellite fam/a.yaml; ln -s .. fam/sub/up; ln -s . fam/me``"""
    fam = tmp_path / "fam"
    (fam / "sub").mkdir(parents=True)
    (fam / "a.yaml").write_text(SATELLITE.read_text())
    (fam / "sub" / "up").symlink_to("..")
    (fam / "me").symlink_to(".")
    return fam


def test_h3_two_symlink_loops_list_the_product_once(tmp_path) -> None:
    start = time.monotonic()
    assert product_paths([loop_family(tmp_path)]) == [tmp_path / "fam" / "a.yaml"]
    assert time.monotonic() - start < 5


def test_o2_a_self_symlink_does_not_repeat_the_product(tmp_path) -> None:
    fam1 = tmp_path / "fam1"
    fam1.mkdir()
    (fam1 / "a.yaml").write_text(SATELLITE.read_text())
    (fam1 / "me").symlink_to(".")
    result = plan_batch([fam1], workers=0)
    assert [Path(r.path).name for r in result.rows] == ["a.yaml"]
    assert result.rows[0].ok


def test_o2_the_same_file_given_twice_or_through_a_link_is_one_row(tmp_path) -> None:
    (tmp_path / "link.yaml").symlink_to(SATELLITE)
    assert product_paths([SATELLITE, tmp_path, SATELLITE]) == [SATELLITE]


def test_o1_an_empty_batch_is_an_error_and_writes_nothing(cli, clean_error, tmp_path) -> None:
    (tmp_path / "empty").mkdir()
    run = cli("batch", tmp_path / "empty", "--out", tmp_path / "r.parquet", "--workers", "1")
    clean_error(run, "empty", "no products found (expected assembly files")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["empty"]


def test_o1_an_empty_folder_among_products_is_a_row_with_its_error(tmp_path) -> None:
    (tmp_path / "empty").mkdir()
    result = plan_batch([SATELLITE, tmp_path / "empty"], workers=0)
    assert len(result.rows) == 2 and result.rows[0].ok
    assert result.rows[1].error == f"{tmp_path / 'empty'}: no products in this folder " + (
        "(expected assembly files (.yaml, .yml, .json), blocking-graph folders or mesh folders)"
    )


# ------------------------------------------------------- cluster options (T4, H2, M7) -------


@pytest.mark.parametrize("command", ["batch", "schedule", "simulate"])
@pytest.mark.parametrize("address", ["tls://127.0.0.1:1", "inproc://x:1", "udp://127.0.0.1:5"])
def test_t4_schemes_dask_rejects_are_one_line(cli, clean_error, tmp_path, command, address):
    args = {
        "batch": ("batch", SATELLITE, "--out", tmp_path / "r.parquet"),
        "schedule": ("schedule", SATELLITE, "--runs", "10"),
        "simulate": ("simulate", ROOT / "examples/parts/rectangle.yaml", "--samples", "5"),
    }[command]
    run = cli(*args, "--scheduler", address)
    clean_error(run, "--scheduler: expected an address like tcp://HOST:PORT", repr(address)[1:-1])
    assert list(tmp_path.iterdir()) == []


def test_m7_a_port_past_65535_is_refused_at_once(cli, clean_error, tmp_path) -> None:
    start = time.monotonic()
    run = cli(
        "batch", SATELLITE, "--out", tmp_path / "r.parquet", "--scheduler", "tcp://127.0.0.1:99999"
    )
    clean_error(run, "--scheduler", "port from 1 to 65535", "tcp://127.0.0.1:99999")
    assert time.monotonic() - start < 5  # not the 10 s connection time-out


@pytest.mark.parametrize("command", ["batch", "schedule", "simulate"])
def test_h2_a_thousand_workers_are_refused_before_a_cluster_starts(
    cli, clean_error, tmp_path, command
) -> None:
    args = {
        "batch": ("batch", SATELLITE, "--out", tmp_path / "r.parquet"),
        "schedule": ("schedule", SATELLITE, "--runs", "10"),
        "simulate": ("simulate", ROOT / "examples/parts/rectangle.yaml", "--samples", "5"),
    }[command]
    start = time.monotonic()
    run = cli(*args, "--workers", "1000")
    clean_error(run, f"--workers: expected at most {max_local_workers()}", "got 1,000")
    assert time.monotonic() - start < 5
    assert list(tmp_path.iterdir()) == []


def test_h2_the_library_checks_the_count_too() -> None:
    with pytest.raises(ValueError, match="workers: expected at most"):
        plan_batch([SATELLITE], workers=max_local_workers() + 1)
    with pytest.raises(ValueError, match="workers: expected at most"), dask_client(workers=1000):
        pass


# ---------------------------------------------------------------- a dead worker (T5) ------


def _abs_or_die(value: int) -> int:
    if value == 0:
        os._exit(1)  # what the OOM killer or a segfault leaves: no exception, no result
    return abs(value)


@pytest.mark.slow
def test_t5_a_task_whose_worker_dies_gets_its_own_result() -> None:
    with dask_client(workers=1) as client:
        results = run_tasks(
            client, _abs_or_die, [(-3,), (0,), (-4,)], on_worker_death=lambda k: f"died {k}"
        )
    assert results == [3, "died 1", 4]


@pytest.mark.slow
def test_t5_without_a_handler_the_death_is_one_error() -> None:
    with dask_client(workers=1) as client, pytest.raises(HyperarcError, match="task 1 of 1"):
        run_tasks(client, _abs_or_die, [(0,)])


@pytest.mark.slow
def test_t5_killing_the_worker_of_one_product_keeps_the_other_rows(tmp_path) -> None:
    """The reproducer: batch good.yaml bomb.yaml --workers 2, then kill -9 the busy worker."""
    (tmp_path / "good.yaml").write_text(SATELLITE.read_text())
    (tmp_path / "bomb.yaml").write_text(BOMB)
    out = tmp_path / "r.parquet"
    proc = subprocess.Popen(
        [sys.executable, "-m", "hyperarc", "batch", "good.yaml", "bomb.yaml", *WORKERS_2],
        cwd=tmp_path,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    try:
        victim = _busiest_child(proc.pid, seconds=60)
        os.kill(victim, signal.SIGKILL)
        stdout, stderr = proc.communicate(timeout=120)
    finally:
        if proc.poll() is None:
            proc.kill()
    assert proc.returncode == 0, stderr
    assert stderr == ""  # no KilledWorker traceback, no Dask log lines
    assert "2 products (1 failed)" in stdout
    rows = {Path(r.path).name: r for r in read_results(out)}
    assert rows["good.yaml"].ok and rows["good.yaml"].nodes == 11
    assert rows["bomb.yaml"].error == f"bomb.yaml: {WORKER_DIED}"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bomb.yaml", "good.yaml", "r.parquet"]


def _busiest_child(parent: int, seconds: float) -> int:
    """The descendant process of `parent` whose memory grows past 300 MB (the bomb's worker)."""
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline:
        listing = subprocess.run(
            ["ps", "-eo", "pid=,ppid=,rss="], capture_output=True, text=True, check=True
        ).stdout
        table = [tuple(map(int, line.split())) for line in listing.splitlines() if line.strip()]
        family, grew = {parent}, True
        while grew:
            grew = False
            for pid, ppid, _ in table:
                if ppid in family and pid not in family:
                    family.add(pid)
                    grew = True
        big = [(rss, pid) for pid, ppid, rss in table if pid in family - {parent} and rss > 300_000]
        if big:
            return max(big)[1]
        time.sleep(0.2)
    raise AssertionError("no worker grew past 300 MB")


# --------------------------------------------------------- dashboard and logs (P4, M8) ------


def test_p4_no_dashboard_and_no_http_routes_unless_asked() -> None:
    with dask_client(workers=1, processes=False) as client:
        scheduler = client.cluster.scheduler
        ports = {s.getsockname()[1] for s in scheduler.http_server._sockets.values()}
        hosts = {s.getsockname()[0] for s in scheduler.http_server._sockets.values()}
        assert 8787 not in ports and hosts == {"127.0.0.1"}
        for path in ("/status", "/info/main/workers.html", "/metrics", "/json/identity.json"):
            with pytest.raises(urllib.error.HTTPError) as refused:
                urllib.request.urlopen(f"http://127.0.0.1:{min(ports)}{path}", timeout=5)
            assert refused.value.code == 404


@pytest.mark.slow
def test_p4_nothing_listens_on_8787_during_a_batch(tmp_path) -> None:
    probe = socket.socket()
    try:
        probe.bind(("127.0.0.1", 8787))  # held, so a Dask that still wants 8787 moves or fails
    except OSError:
        pytest.skip("port 8787 is in use on this machine")
    try:
        result = plan_batch([SATELLITE], workers=1)
    finally:
        probe.close()
    assert result.rows[0].ok


@pytest.mark.slow
def test_m8_sigterm_during_a_batch_is_one_line(tmp_path) -> None:
    (tmp_path / "bomb.yaml").write_text(BOMB)
    proc = subprocess.Popen(
        [sys.executable, "-m", "hyperarc", "batch", "bomb.yaml", "--out", "r.parquet", *WORKERS_1],
        cwd=tmp_path,
        stderr=subprocess.PIPE,
        text=True,
    )
    _busiest_child(proc.pid, seconds=60)
    proc.send_signal(signal.SIGTERM)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 143
    assert err.strip() == "hyperarc: error: terminated"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bomb.yaml"]


# ------------------------------------------------------------------- outputs (O4, P1, P3) ---


def test_o4_an_unwritable_csv_is_found_before_planning_and_nothing_is_written(
    cli, clean_error, tmp_path
) -> None:
    (tmp_path / "d" / "r.csv").mkdir(parents=True)
    run = cli("batch", SATELLITE, "--out", tmp_path / "d/r.parquet", "--csv", "--workers", "1")
    clean_error(run, "r.csv", "expected a file name for the output, found a folder")
    assert sorted(p.name for p in (tmp_path / "d").iterdir()) == ["r.csv"]


def test_o4_several_outputs_are_all_or_nothing(tmp_path) -> None:
    (tmp_path / "a.txt").write_text("old a")

    def fail(tmp: Path) -> None:
        raise OSError(28, "No space left on device")

    with pytest.raises(OutputError, match=r"b\.txt: cannot write: no space left on device"):
        write_all_with(
            [(tmp_path / "a.txt", lambda t: t.write_text("new")), (tmp_path / "b.txt", fail)]
        )
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.txt"]
    assert (tmp_path / "a.txt").read_text() == "old a"


def test_p1_a_fifo_output_is_refused_and_kept(cli, clean_error, tmp_path) -> None:
    fifo = tmp_path / "out.json"
    os.mkfifo(fifo)
    run = cli("graph", SATELLITE, "--out", fifo)
    clean_error(run, "out.json", "expected a regular file to replace, found a FIFO")
    assert fifo.is_fifo() and sorted(p.name for p in tmp_path.iterdir()) == ["out.json"]


def test_p1_a_fifo_table_target_is_refused_before_planning(cli, clean_error, tmp_path) -> None:
    os.mkfifo(tmp_path / "r.parquet")
    run = cli("batch", SATELLITE, "--out", tmp_path / "r.parquet", "--workers", "1")
    clean_error(run, "r.parquet", "found a FIFO")
    assert (tmp_path / "r.parquet").is_fifo()


def test_p1_a_link_to_a_regular_file_is_still_written(tmp_path) -> None:
    (tmp_path / "real.json").write_text("old")
    (tmp_path / "link.json").symlink_to(tmp_path / "real.json")
    write_text_atomically(tmp_path / "link.json", "new")
    assert (tmp_path / "link.json").read_text() == "new"
    with pytest.raises(InputError, match="found a FIFO"):
        os.mkfifo(tmp_path / "p.json")
        (tmp_path / "p-link.json").symlink_to(tmp_path / "p.json")
        write_text_atomically(tmp_path / "p-link.json", "x")
    assert (tmp_path / "p.json").is_fifo()


@pytest.mark.slow
@pytest.mark.skipif(not MOLD.is_dir(), reason="the shared benchmark data is not present")
def test_p3_sighup_during_a_write_removes_the_temporary_file(tmp_path) -> None:
    """The reproducer: SIGHUP while the shear mold's graph is being written."""
    target = tmp_path / "gh.json"
    target.write_text("old")
    proc = subprocess.Popen(
        [sys.executable, "-m", "hyperarc", "graph", str(MOLD), "--out", str(target)],
        stderr=subprocess.PIPE,
        text=True,
    )
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline and not any(
        p.name.startswith(".gh.") for p in tmp_path.iterdir()
    ):
        time.sleep(0.005)
    proc.send_signal(signal.SIGHUP)
    _, err = proc.communicate(timeout=60)
    if proc.returncode == 0:
        pytest.skip("the graph was written before the signal arrived")
    assert proc.returncode == 129, err
    assert err.strip() == "hyperarc: error: hung up"
    assert target.read_text() == "old"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["gh.json"]


@pytest.mark.skipif(
    __import__("importlib.util").util.find_spec("bokeh") is not None, reason="bokeh is installed"
)
def test_p4_dashboard_only_when_asked_and_then_it_needs_bokeh(cli, clean_error, tmp_path) -> None:
    run = cli("batch", SATELLITE, "--out", tmp_path / "r.parquet", "--workers", "1", "--dashboard")
    clean_error(run, "the Dask dashboard needs bokeh")
    assert list(tmp_path.iterdir()) == []


# ------------------------------------------------- fuzz: hostile batch folders (issue 24) ---

from hypothesis import HealthCheck, given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

# A folder tree as a list of entries (path inside the root, kind, link target): product
# files, other files, empty folders, and links to folders up or across the tree (loops),
# to files (duplicates), to themselves and to nothing (dangling); and product names that
# cannot be read (S5): a FIFO, two links pointing at each other, bytes that are not UTF-8,
# an empty file, a folder named like a product.
_FOLDERS = ["", "a", "a/b", "c"]
_UNREADABLE = ["fifo", "link-loop", "binary", "empty-file"]
_ENTRY = st.tuples(
    st.sampled_from(_FOLDERS),
    st.sampled_from(
        ["product", "text", "folder", "link-folder", "link-file", "dangling", "yaml-folder"]
    )
    | st.sampled_from(_UNREADABLE),
    st.sampled_from(_FOLDERS),
    st.integers(0, 3),
)


def _build_tree(root: Path, entries: list[tuple[str, str, str, int]]) -> None:
    for folder in _FOLDERS:
        (root / folder).mkdir(parents=True, exist_ok=True)
    (root / "a" / "p0.yaml").write_text(SATELLITE.read_text())
    for k, (where, kind, target, n) in enumerate(entries):
        place = root / where
        if kind == "product":
            (place / f"p{k}.yaml").write_text(SATELLITE.read_text())
        elif kind == "text":
            (place / f"note{k}.txt").write_text("not a product")
        elif kind == "folder":
            (place / f"empty{k}").mkdir(exist_ok=True)
        elif kind == "link-folder":
            (place / f"to{k}").symlink_to(os.path.relpath(root / target, place))
        elif kind == "link-file":
            (place / f"same{k}.yaml").symlink_to(root / "a" / "p0.yaml")
        elif kind == "dangling":
            (place / f"gone{k}.yaml").symlink_to(place / f"missing{n}.yaml")
        elif kind == "yaml-folder":
            (place / f"folder{k}.yaml").mkdir()
        elif kind == "fifo":
            os.mkfifo(place / f"bad{k}.yaml")
        elif kind == "link-loop":
            (place / f"bad{k}.yaml").symlink_to(f"loop{k}.yaml")
            (place / f"loop{k}.yaml").symlink_to(f"bad{k}.yaml")
        elif kind == "binary":
            (place / f"bad{k}.yaml").write_bytes(b"\xff\xfe\x00name")
        else:
            (place / f"bad{k}.yaml").write_bytes(b"")


@settings(
    max_examples=40,
    deadline=None,
    derandomize=True,
    database=None,
    suppress_health_check=[HealthCheck.function_scoped_fixture],
)
@given(entries=st.lists(_ENTRY, max_size=12))
def test_fuzz_batch_folders_end_and_list_each_real_file_once(tmp_path_factory, entries) -> None:
    root = tmp_path_factory.mktemp("tree")
    _build_tree(root, entries)
    start = time.monotonic()
    listed = product_paths([root, root / "a"])
    assert time.monotonic() - start < 10
    real = [os.path.realpath(p) for p in listed]
    assert len(real) == len(set(real))  # each real file once, whatever the links
    # Every product file physically in the tree, found once (a link to a file counts as it).
    expected = {os.path.realpath(p) for p in root.rglob("*.yaml") if p.is_file()}
    existing = {r for r in real if os.path.isfile(r)}
    assert existing == expected
    # A product name that cannot be read is listed (it becomes the batch's error row), never
    # skipped: every FIFO, looping link and damaged file of the tree is among the paths.
    unreadable = {
        os.path.realpath(p) for folder in _FOLDERS for p in (root / folder).glob("bad*.yaml")
    }
    assert unreadable <= set(real)
