#!/usr/bin/env python3
"""Kept for scripts and tests that call python/plot_profiles.py: the code lives in the plotting
package sphlab_plots (profiles.py), which `sphlab plot`, `sphlab report` and `sphlab paper` share."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from sphlab_plots import profiles as _impl  # noqa: E402

if __name__ == "__main__":
    sys.exit(_impl.main())
sys.modules[__name__] = _impl
