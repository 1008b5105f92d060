"""bench/paper_wall_time.sh: the whole paper's wall time summed over resumed invocations."""
import subprocess
import tempfile
import unittest
from pathlib import Path

SCRIPT = Path(__file__).resolve().parents[2] / "bench" / "paper_wall_time.sh"


def run(*args):
    return subprocess.run(["bash", str(SCRIPT), *args], capture_output=True, text=True)


class PaperWallTime(unittest.TestCase):
    def test_sums_a_killed_invocation_to_its_last_beat_and_a_finished_one_to_its_end(self):
        with tempfile.TemporaryDirectory() as d:
            ledger = Path(d) / "ledger.txt"
            # First sitting killed 3600 s in (its last beat), the second resumed and finished
            # after 1800 s: 5400 s in all; the time between the sittings does not count.
            ledger.write_text(
                "start 1000 2026-12-15T00:00:00Z abc\n"
                "beat 1060 1.0 1.0 1.0\n"
                "beat 4600 2.0 2.0 2.0\n"
                "start 90000 2026-12-16T00:00:00Z def\n"
                "beat 90060 2.0 2.0 2.0\n"
                "end 91800 2026-12-16T00:30:00Z rc=0\n")
            r = run("--sum", d, str(ledger))
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertIn("2 invocation(s), 5400 s = 1.50 h of wall time, the last one finished", r.stdout)
            # Still running (no end yet): counted to the last beat, and said to be unfinished.
            ledger.write_text("start 1000 x abc\nbeat 1120 1.0 1.0 1.0\n")
            r = run("--sum", d, str(ledger))
            self.assertIn("1 invocation(s), 120 s", r.stdout)
            self.assertIn("not finished yet", r.stdout)

    def test_a_missing_ledger_or_binary_is_an_input_error_naming_the_path(self):
        with tempfile.TemporaryDirectory() as d:
            r = run("--sum", d, str(Path(d) / "none.txt"))
            self.assertEqual(r.returncode, 2)
            self.assertIn("none.txt", r.stderr)
            r = run(d, str(Path(d) / "ledger.txt"), str(Path(d) / "no-sphlab"))
            self.assertEqual(r.returncode, 2)
            self.assertIn("no-sphlab", r.stderr)
            self.assertFalse((Path(d) / "ledger.txt").exists())


if __name__ == "__main__":
    unittest.main()
