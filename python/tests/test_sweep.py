"""Damage sweeps from Python: the local run, the same sweep on a local Dask cluster with two
workers (identical rows), resuming, pickling the plan, pandas."""

import pickle
import sqlite3
from fractions import Fraction

import pytest

import hensel_lab as hl
import hensel_lab.sweep as sw

SPEC = """format = 1
name = "tail damage"
[pilot]
e_plus = [-2, 2]
f_plus = [-1, 1]
[analysis]
grid = 2
subdivision = 0
[[axis]]
name = "tail"
scale = ["Php", "Pvp", "Qh", "Qv", "Qvv"]
values = [1, 0.5]
[[axis]]
name = "alpha"
set = "alpha_m0"
values = ["1/1000", "1/100"]
"""


def table(store):
    with sqlite3.connect(str(store)) as c:
        return c.execute("SELECT * FROM points ORDER BY point").fetchall()


def test_the_plan_reads_exactly_and_pickles(tmp_path):
    spec = tmp_path / "tail.toml"
    spec.write_text(SPEC)
    plan = sw.plan_of(spec)
    assert len(plan) == 4 and plan.axes == ["tail", "alpha"]
    assert plan.point(1) == {"tail": Fraction(1), "alpha": Fraction(1, 100)}
    again = pickle.loads(pickle.dumps(plan))
    assert again.canonical == plan.canonical and again.fingerprint == plan.fingerprint
    with pytest.raises(hl.InvalidInput, match="pilot variable"):
        hl.SweepPlan.from_spec(SPEC.replace('"alpha_m0"', '"e_plus"'))


def test_half_plane_rows_follow_the_closed_form(tmp_path):
    # the closed form: abscissa e + |f| - (tail + alpha); stable fraction of [-2, 2] x [-1, 1]
    spec = tmp_path / "hp.toml"
    spec.write_text(SPEC.replace('values = ["1/1000", "1/100"]', 'values = ["-3", "-2"]'))
    store = tmp_path / "hp.sqlite"
    out = sw.run_local(spec, store, evaluator="half-plane", threads=2)
    assert out["evaluated"] == 4
    rows = sw.read_rows(store)
    for r in rows:
        c = sum(Fraction(x) for x in r["coords"])
        # area of {e + |f| < c} in the rectangle, by integrating the clipped length over f
        n = 20000
        area = sum(
            min(max(c - abs(Fraction(2 * k + 1 - n, n)) + 2, 0), 4) for k in range(n)
        ) * Fraction(2, n)
        assert abs(r["stable_fraction"] - float(area / 8)) < 1e-7
        # the optimum (-2, 0): abscissa -2 - c, enclosed by doubles rounded outward
        assert r["optimum_abscissa_lo"] <= float(-2 - c) <= r["optimum_abscissa_hi"]
        assert (r["optimum_e_plus"], r["optimum_f_plus"]) == ("-2", "0")
    frame = sw.read_points(store)
    assert list(frame["tail_exact"]) == ["1", "1", "1/2", "1/2"]


def test_dask_sweep_is_identical_to_the_local_run(tmp_path):
    distributed = pytest.importorskip(
        "distributed", reason="dask.distributed is not installed (pip install 'dask[distributed]')"
    )
    spec = tmp_path / "tail.toml"
    spec.write_text(SPEC)
    local = tmp_path / "local.sqlite"
    first = sw.run_local(spec, local)
    assert (first["evaluated"], first["failed"]) == (4, 0)
    remote = tmp_path / "dask.sqlite"
    # two workers in this process (threads, not processes): the tasks go through Dask's
    # scheduler, serialisation and the store exactly as on a real cluster, without the nanny
    # and worker processes, whose shutdown once hung a CI run for over ten minutes (workers
    # busy in their event loops after the tasks had finished; not reproduced since)
    with distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=False, dashboard_address=None
    ) as cluster, distributed.Client(cluster) as client:
        # half of it first (as a run killed midway would leave it), then the rest on Dask
        sw.run_local(spec, remote, shard="0/2")
        out = sw.run_dask(spec, remote, client=client, points_per_task=1)
        assert (out["skipped"], out["evaluated"], out["workers"]) == (2, 2, 2)
        again = sw.run_dask(spec, remote, client=client)
        assert again["evaluated"] == 0
    assert sw.read_rows(remote) == sw.read_rows(local)
    assert table(remote) == table(local)
    # the paper's aircraft at alpha_m0 = 1/1000, e = f = 0 is unstable: +0.002881
    nominal = sw.read_points(local)["nominal_abscissa_hi"][0]
    assert abs(nominal - 0.002881) < 1e-6
