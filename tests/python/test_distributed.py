"""The Dask driver (python/adsbtrack/distributed.py) on a LocalCluster of two worker
processes: a study merged byte for byte as the local `adsbtrack study` merges it, with a
worker killed in the middle; a rerun that does nothing; dataset-wide tuning with the same
parameters on local cores and on Dask. Run by CTest (tests/python.cmake) with PYTHONPATH at
build/python and ADSBTRACK_BINARY set."""

import json
import os
import signal
import subprocess
import threading
import time

import pytest

distributed = pytest.importorskip("distributed")

from adsbtrack import distributed as driver  # noqa: E402 (after the skip)

# Debian 12's tornado warns of its own event-loop use inside distributed.
pytestmark = pytest.mark.filterwarnings("ignore::DeprecationWarning:tornado")

BINARY = os.environ["ADSBTRACK_BINARY"]
SOURCE = os.environ["ADSBTRACK_SOURCE_DIR"]
# The smallest study with every task kind: 2 test flights, 1 validation flight, one
# training size, one epoch.
STUDY_FLAGS = ["--quick", "--test_count=2", "--val_count=1", "--train_sizes=2", "--epochs=1",
               "--bootstrap_resamples=200", "--threads=1"]
MERGED = ("study.json", "study.md", "learning_curve_x1.png", "paired_differences_x1.png")


def read(path):
    with open(path, "rb") as f:
        return f.read()


def task_files(folder):
    """Every task output under `folder` with its modification time."""
    files = {}
    for root, _, names in os.walk(folder):
        for name in names:
            path = os.path.join(root, name)
            files[os.path.relpath(path, folder)] = os.stat(path).st_mtime_ns
    return files


@pytest.fixture(scope="module")
def local_study(tmp_path_factory):
    out = tmp_path_factory.mktemp("local") / "study"
    done = subprocess.run([BINARY, "study", "--out=%s" % out, *STUDY_FLAGS],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    return out


@pytest.fixture(scope="module")
def client():
    cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                       dashboard_address=None)
    with distributed.Client(cluster) as c:
        yield c
    cluster.close()


def test_a_study_on_dask_with_a_worker_killed_merges_as_the_local_run(local_study, client,
                                                                      tmp_path):
    out = tmp_path / "study"
    pids = client.run(os.getpid)  # worker address -> process id
    errors, ran = [], []

    def run():
        try:
            ran.extend(driver.run_study(["--out=%s" % out, *STUDY_FLAGS], client=client,
                                        log=lambda line: None))
        except Exception as error:  # noqa: BLE001 (re-raised by the assertion below)
            errors.append(error)

    thread = threading.Thread(target=run)
    thread.start()
    # Kill the worker running a per-flight oracle (the longest tasks) while it runs.
    killed = None
    deadline = time.monotonic() + 300
    while killed is None and thread.is_alive() and time.monotonic() < deadline:
        for address, keys in client.processing().items():
            if any("/test/flight" in str(k) and "/n2/" not in str(k) for k in keys):
                time.sleep(1.0)  # well inside the task (an oracle takes seconds)
                os.kill(pids[address], signal.SIGKILL)
                killed = address
                break
        time.sleep(0.2)
    thread.join(timeout=600)
    assert not thread.is_alive()
    assert not errors, errors
    assert killed is not None, "no oracle task was seen running"
    assert len(ran) == 10  # 3 simulations, 2 oracles, 2 fits, 1 training, 2 scorings
    for name in MERGED:
        assert read(out / name) == read(local_study / name), name

    # Complete: a rerun submits nothing and writes nothing.
    before = task_files(out)
    assert driver.run_study(["--out=%s" % out, *STUDY_FLAGS], client=client,
                            log=lambda line: None) == []
    assert task_files(out) == before


def test_the_merge_names_the_missing_task(local_study, tmp_path):
    missing = "regime-1/n2/test/flight02.json"
    out = tmp_path / "study"
    subprocess.run(["cp", "-a", str(local_study), str(out)], check=True)
    os.remove(out / missing)
    done = subprocess.run([BINARY, "study", "--out=%s" % out, *STUDY_FLAGS, "--merge_only"],
                          capture_output=True, text=True)
    assert done.returncode == 2
    assert missing in done.stderr
    # The driver runs just that task and merges the same bytes again.
    assert driver.run_study(["--out=%s" % out, *STUDY_FLAGS], jobs=2,
                            log=lambda line: None) == [missing]
    assert read(out / "study.json") == read(local_study / "study.json")


def parameters_without_times(path):
    document = json.loads(read(path))
    document.pop("comment")  # the fit's account: its times differ between runs
    return document


def test_dataset_oracles_on_local_cores_and_on_dask_agree(client, tmp_path):
    dataset = os.path.join(SOURCE, "data", "uav10", "dataset.json")
    budget = ["--starts=1", "--max_iterations=4", "--polish_iterations=4",
              "--perturbation_rounds=0", "--kicks=0", "--final_cloud_samples=0"]
    manifest = json.loads(read(dataset))
    manifest["flights"] = manifest["flights"][:3]
    small = tmp_path / "data"
    small.mkdir()
    for flight in manifest["flights"]:
        os.symlink(os.path.join(SOURCE, "data", "uav10", flight["file"]), small / flight["file"])
    (small / "dataset.json").write_text(json.dumps(manifest))
    local = driver.tune_flights(tmp_path / "local", dataset=str(small / "dataset.json"),
                                tune_args=budget, jobs=2, log=lambda line: None)
    on_dask = driver.tune_flights(tmp_path / "dask", dataset=str(small / "dataset.json"),
                                  tune_args=budget, client=client, log=lambda line: None)
    assert [r["flight"] for r in local] == ["flight01", "flight02", "flight03"]
    for row, other in zip(local, on_dask):
        assert row["rmse_total_m"] == other["rmse_total_m"]
        assert row["rmse_total_m"] < row["rmse_total_m_before"]
        assert (parameters_without_times(tmp_path / "local" / (row["flight"] + ".json")) ==
                parameters_without_times(tmp_path / "dask" / (row["flight"] + ".json")))
    summary = json.loads(read(tmp_path / "dask" / "summary.json"))
    assert summary["objective"] == "rmse" and len(summary["flights"]) == 3
    assert "| flight03 |" in (tmp_path / "dask" / "summary.md").read_text()


def test_likelihood_tuning_of_recordings_without_truth(tmp_path):
    sample = os.path.join(SOURCE, "data", "samples", "opensky-belevingsvlucht-head.csv")
    rows = driver.tune_flights(tmp_path / "out", inputs=[sample], objective="likelihood",
                               tune_args=["--starts=1", "--max_iterations=3"], jobs=1,
                               log=lambda line: None)
    assert rows[0]["flight"] == "opensky-belevingsvlucht-head"
    assert rows[0]["objective"] == "likelihood"
    with pytest.raises(ValueError, match="no such file"):
        driver.tune_flights(tmp_path / "out", inputs=[str(tmp_path / "nothing.csv")],
                            objective="likelihood", log=lambda line: None)


def test_two_recordings_with_one_file_name_get_a_fit_each(tmp_path):
    sample = os.path.join(SOURCE, "data", "samples", "opensky-belevingsvlucht-head.csv")
    with open(sample, encoding="utf-8") as f:
        lines = f.readlines()
    for folder, rows in (("a", lines[:400]), ("b", lines[:1] + lines[400:800])):
        os.makedirs(tmp_path / folder)
        with open(tmp_path / folder / "flight01.csv", "w", encoding="utf-8") as f:
            f.writelines(rows)
    rows = driver.tune_flights(tmp_path / "out", inputs=[str(tmp_path / "a"), str(tmp_path / "b")],
                               objective="likelihood",
                               tune_args=["--starts=1", "--max_iterations=2"], jobs=1,
                               log=lambda line: None)
    names = [row["flight"] for row in rows]
    assert len(names) == 2 and len(set(names)) == 2, names
    fits = [row["parameters"] for row in rows]
    assert len(set(fits)) == 2, fits
    for fit in fits:
        assert (tmp_path / "out" / fit).is_file()


def test_a_failing_task_is_retried_then_reported(tmp_path):
    bad = tmp_path / "bad.csv"
    bad.write_text("t_s,lon_deg,lat_deg,alt_m\n0,abc,52,100\n")
    with pytest.raises(driver.TaskFailed, match="exit 2"):
        driver.tune_flights(tmp_path / "out", inputs=[str(bad)], objective="likelihood",
                            jobs=1, retries=1, log=lambda line: None)
    assert not (tmp_path / "out" / "bad.json").exists()
