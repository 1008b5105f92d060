"""sphlab.Simulation: stepping, zero-copy read-only views that keep the simulation alive,
observe(), checkpoint and resume."""
import gc

import numpy as np
import pytest

import sphlab


@pytest.fixture
def sim():
    return sphlab.Simulation(sphlab.Case.default().set("time.end", 20.0))


def address(a):
    return a.__array_interface__["data"][0]


def test_views_are_zero_copy_and_read_only(sim):
    x = sim.x
    assert address(x) == address(sim.x)  # the same memory twice: no copy
    assert not x.flags.writeable and not x.flags.owndata
    with pytest.raises(ValueError):
        x[0] = 1.0
    n = len(sim)
    for name, dtype in [("x", np.float64), ("y", np.float64), ("vx", np.float64), ("vy", np.float64),
                        ("density", np.float64), ("pressure", np.float64), ("kind", np.int32), ("wall", np.int32),
                        ("id", np.int32)]:
        view = getattr(sim, name)
        assert view.shape == (n,) and view.dtype == dtype, name
    px, py = sim.positions
    assert address(px) == address(sim.x) and address(py) == address(sim.y)
    assert sim.n_fluid == 760
    assert set(np.unique(sim.kind)) == {0, 1, 2}
    assert (sim.kind[:sim.n_fluid] == 0).all()
    assert (sim.wall[:sim.n_fluid] == -1).all() and (sim.kind[sim.n_fluid:] == 1 + sim.wall[sim.n_fluid:]).all()
    assert address(sim.wall) == address(sim.wall)  # wall is the stored array; kind is derived from it


def test_a_view_keeps_the_simulation_alive():
    s = sphlab.Simulation(sphlab.Case.default())
    y = s.y
    expected = y.copy()
    del s
    gc.collect()
    assert (y == expected).all()  # still the simulation's memory, kept alive by the view's base
    assert isinstance(y.base, sphlab.Simulation)


def test_step_advances_and_ids_follow_particles_through_resorts(sim):
    sim.step(10)
    assert sim.t == pytest.approx(0.2)
    assert sim.step_index == 10
    sim.step(500)
    ids, vy = sim.id.copy(), sim.vy.copy()
    assert sorted(ids) == list(range(len(sim)))  # a permutation of the initial lattice
    order = np.argsort(ids)
    assert (ids[order] == np.arange(len(sim))).all()
    moving = vy[sim.kind == 2]
    assert np.allclose(moving, 0.2)


def test_observe_is_a_timeseries_row(sim):
    sim.step(50)
    row = sim.observe()
    assert row["t"] == pytest.approx(1.0)
    for key in ("wall_fx", "wall_fy", "tau", "mu_ratio", "kinetic_energy", "density_deviation",
                "dissipation_total", "rightmost_vy", "rightmost_v_series", "wall_velocity", "max_speed"):
        assert key in row
    assert row["wall_velocity"] == pytest.approx(0.2)
    assert row["mu_ratio"] > 0


def test_observe_matches_the_runs_timeseries(shared_run):
    s = sphlab.Simulation(shared_run.case)
    s.step(500)
    row = s.observe()
    ts = shared_run.timeseries
    at = ts[ts["t"] == 10.0].iloc[0]
    for key in ("wall_fy", "mu_ratio", "kinetic_energy", "density_deviation"):
        assert row[key] == pytest.approx(at[key], rel=1e-12, abs=0), key


def test_checkpoint_and_resume_continue_bit_for_bit(tmp_path):
    case = sphlab.Case.default().set("time.end", 20.0)
    a = sphlab.Simulation(case)
    a.step(200)
    a.checkpoint(str(tmp_path / "state.bin"))
    a.step(300)
    b = sphlab.Simulation.resume(str(tmp_path / "state.bin"))
    assert b.t == pytest.approx(4.0)
    b.step(300)
    ia, ib = np.argsort(a.id), np.argsort(b.id)
    assert (a.x[ia] == b.x[ib]).all() and (a.vy[ia] == b.vy[ib]).all()


def test_resume_a_run_directory(shared_run):
    s = sphlab.Simulation.resume(str(shared_run.directory))
    assert s.t == pytest.approx(20.0)


def test_a_negative_step_count_is_refused(sim):
    with pytest.raises(sphlab.InputError):
        sim.step(-1)


def test_the_gil_is_released_while_stepping():
    """Another Python thread runs while a Simulation steps (the step loop holds no GIL)."""
    import threading
    import time
    s = sphlab.Simulation(sphlab.Case.default())
    done = threading.Event()

    def work():
        s.step(3000)
        done.set()

    worker = threading.Thread(target=work)
    start = time.perf_counter()
    worker.start()
    spins = 0
    while not done.is_set():
        spins += 1
    worker.join()
    elapsed = time.perf_counter() - start
    assert s.step_index == 3000
    assert spins > 1000 * elapsed, (spins, elapsed)  # the main thread kept running Python code
