"""The report in a real browser: headless Debian chromium loads the page of a run and of a
study with no console errors, the headings and numbers are in the rendered DOM, the table
sorts on a click, and a screenshot is not blank. Skipped where chromium is absent
(scripts/install-deps.sh installs it, so CI runs it)."""
import shutil
import subprocess
import tempfile
from pathlib import Path

import pytest

from conftest import cli
from test_plots import study_dir  # noqa: F401 (fixture)

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
pytestmark = pytest.mark.skipif(CHROMIUM is None, reason="chromium is not installed (apt install chromium; "
                                                         "scripts/install-deps.sh does it)")

# Headless as root on a closed network: without these it waits on the sandbox and the network.
FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync",
         "--enable-logging=stderr", "--v=0", "--hide-scrollbars"]


def chromium(url, *extra):
    """(stdout, console lines) of one chromium run on url, with a fresh profile."""
    with tempfile.TemporaryDirectory() as profile:
        result = subprocess.run([CHROMIUM, *FLAGS, f"--user-data-dir={profile}", *extra, url],
                                capture_output=True, text=True, timeout=120)
    console = [l for l in result.stderr.splitlines() if ":CONSOLE" in l or "Uncaught" in l]
    return result.stdout, console


def test_the_console_check_sees_errors(tmp_path):
    page = tmp_path / "bad.html"
    page.write_text("<html><body><script>missing_function();</script></body></html>")
    _, console = chromium(page.as_uri(), "--dump-dom")
    assert any("Uncaught ReferenceError" in l for l in console)


def test_run_report_in_chromium(shared_run, tmp_path):
    out = tmp_path / "report.html"
    cli("report", shared_run.directory, "-o", out)
    dom, console = chromium(out.as_uri(), "--dump-dom")
    assert console == []
    for heading in ("sphlab run report", "Prediction vs measurement", "Advice", "Summary", "Figures",
                    "Resolved case"):
        assert heading in dom
    mean = shared_run.summary["effective_viscosity"]["mean"]
    assert f"{mean:.6g}" in dom
    shot = tmp_path / "shot.png"
    _, console = chromium(out.as_uri(), f"--screenshot={shot}", "--window-size=1200,1600")
    assert console == []
    assert_not_blank(shot)


def test_study_report_sorts_in_chromium(study_dir, tmp_path):  # noqa: F811
    out = tmp_path / "study.html"
    cli("report", study_dir, "-o", out)
    # Click the mu_ratio header twice (descending) and record the order of run_dir in the DOM.
    probe = tmp_path / "probe.html"
    probe.write_text(out.read_text().replace("</body>", """<script>
var table = document.getElementById('cases');
var headers = Array.prototype.map.call(table.tHead.rows[0].cells, function (c) { return c.textContent; });
var th = table.tHead.rows[0].cells[headers.indexOf('mu_ratio')];
th.click(); th.click();
var col = headers.indexOf('run_dir');
document.body.setAttribute('data-order', Array.prototype.map.call(table.tBodies[0].rows,
  function (r) { return r.cells[col].textContent; }).join(','));
</script></body>"""))
    dom, console = chromium(probe.as_uri(), "--dump-dom")
    assert console == []
    assert "sphlab study report" in dom and "Cases" in dom
    assert 'data-order="b,a,c"' in dom  # 1.02, 1.001, then the empty cell


def assert_not_blank(path):
    image = pytest.importorskip("matplotlib.image").imread(str(path))
    assert image.shape[0] > 500 and image.shape[1] > 500
    assert image.std() > 0.02  # not one colour
    assert (image[..., :3].mean(axis=2) < 0.5).mean() > 0.005  # some dark text or lines
