"""Tests of what python/sphlab_plots/corrections.py derives from a corrections study: the labels of
the corrections, the table's cells (measured, stopped, not run, the uncorrected fallback to the
shipped curve) and the points `sphlab advise` reads.

Run by CTest (label "python"): python3 -m unittest discover -s tests/python
"""
import csv
import json
import os
import shutil
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
from sphlab_plots import corrections  # noqa: E402

COLUMNS = ["walls.right_velocity", "corrections.kernel_gradient", "corrections.shifting", "corrections.remesh_every",
           "ratio", "mu_ratio", "mu_ratio_stderr", "steady", "dissipation_total", "dissipation_theoretical",
           "ns_per_particle_step", "status", "run_dir"]


def write_study(root, name, rows):
    directory = os.path.join(root, name)
    os.makedirs(directory)
    with open(os.path.join(directory, "results.csv"), "w", newline="", encoding="utf-8") as handle:
        writer = csv.DictWriter(handle, fieldnames=COLUMNS)
        writer.writeheader()
        for r in rows:
            writer.writerow(r)
            run = os.path.join(directory, r["run_dir"])
            os.makedirs(run)
            with open(os.path.join(run, "summary.json"), "w", encoding="utf-8") as s:
                json.dump({"corrections": {"momentum_residual_relative": 1e-12}}, s)
            with open(os.path.join(run, "order.csv"), "w", encoding="utf-8") as o:
                o.write("x,y,psi4,psi6,bonds\n0,0,0.2,0.5,6\n1,0,0.2,0.7,6\n")


def case(v0, ratio, mu, status="finished", **keys):
    r = {"walls.right_velocity": v0, "corrections.kernel_gradient": "false", "corrections.shifting": "none",
         "corrections.remesh_every": "0", "ratio": repr(ratio), "mu_ratio": repr(mu), "mu_ratio_stderr": "0.001",
         "steady": "1", "dissipation_total": repr(mu), "dissipation_theoretical": "1.0", "ns_per_particle_step": "300",
         "status": status}
    r.update(keys)
    r["run_dir"] = "_".join(f"{k}={v}" for k, v in sorted(keys.items())) + f"v{v0}" or f"v{v0}"
    return r


class CorrectionsTable(unittest.TestCase):
    def setUp(self):
        self.root = tempfile.mkdtemp()
        self.data = os.path.join(self.root, "data")
        os.makedirs(self.data)
        with open(os.path.join(self.data, "measured_mu_ratio.csv"), "w", encoding="utf-8") as handle:
            handle.write("# test curve\nstiffness,v0,ratio,mu_ratio,mu_ratio_stderr,steady,excess_nominal,excess_total\n"
                         "6.5,0.05,0.0007692,1.1052,0.0029,1,0,0\n")
        runs = os.path.join(self.root, "runs")
        write_study(runs, "corrections", [
            case(0.025, 3.846e-4, 1.4266),
            case(0.025, 3.846e-4, 0.9973, **{"corrections.kernel_gradient": "true"}),
            case(0.025, 3.846e-4, float("nan"), status="failed", **{"corrections.shifting": "lind"}),
        ])
        self.runs = runs

    def tearDown(self):
        shutil.rmtree(self.root)

    def test_labels_name_each_correction(self):
        self.assertEqual(corrections.label({"corrections.kernel_gradient": "true"}), "kernel gradient")
        self.assertEqual(corrections.label({"corrections.shifting": "sun", "corrections.remesh_every": "10"}),
                         "shifting (Sun δ+) + remesh every 10 steps")
        self.assertEqual(corrections.label({}), "uncorrected")

    def test_table_and_advise_points(self):
        out = os.path.join(self.root, "out")
        self.assertEqual(corrections.main(["--runs", self.runs, "--out", out, "--data", self.data]), 0)
        with open(os.path.join(out, "tables.md"), encoding="utf-8") as handle:
            table = handle.read()
        self.assertIn("| kernel gradient | 0.9973 ± 0.0010 | not run |", table)
        self.assertIn("| shifting (Lind) | stopped |", table)
        # The uncorrected case not run again at 7.7e-4: the shipped curve's value.
        self.assertIn("| uncorrected | 1.4266 ± 0.0010 | 1.1052 ± 0.0029 |", table)
        self.assertIn("0.600", table)  # mean psi6 of the two particles
        with open(os.path.join(self.data, "measured_corrections.csv"), encoding="utf-8") as handle:
            lines = [l for l in handle.read().splitlines() if not l.startswith("#")]
        self.assertEqual(lines[0], "correction,ratio,mu_ratio,stderr,steady,status")
        self.assertIn('"kernel gradient",0.0003846,0.9973,0.001,1,finished', lines)
        self.assertTrue(any(l.startswith('"shifting (Lind)"') and l.endswith("failed") for l in lines))
        self.assertTrue(os.path.getsize(os.path.join(out, "corrections.png")) > 10000)


if __name__ == "__main__":
    unittest.main()
