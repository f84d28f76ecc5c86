"""Shared by the Pinocchio scripts: a venv with `pin` and `example-robot-data` (pinned to the
versions the README cites), and where the example-robot-data URDFs are."""
import glob
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
DEFAULT_VENV = os.path.join(ROOT, ".venv-pinocchio")
# The reference versions: results and figures in the README and benches/README.md are for these.
PIN = "pin==4.1.0"
ROBOTS = "example-robot-data==6.0.0"
PYBULLET = "pybullet==3.2.7"
SYMPY = "sympy==1.14.0"


def ensure_venv(venv, extra=()):
    """Re-runs the calling script inside `venv`, creating it and installing pin (and the
    `extra` (module, PyPI package) pairs) if needed."""
    py = os.path.join(venv, "bin", "python")
    if os.path.abspath(sys.prefix) == os.path.abspath(venv):
        return
    if not os.path.exists(py):
        subprocess.check_call([sys.executable, "-m", "venv", venv])
    probe = subprocess.run(
        [py, "-c", "import importlib.metadata as m; assert m.version('pin') == '4.1.0'; import pinocchio"],
        capture_output=True,
    )
    if probe.returncode != 0:
        subprocess.check_call([py, "-m", "pip", "install", "-q", PIN, ROBOTS])
    for module, package in extra:
        probe = subprocess.run([py, "-c", f"import {module}"], capture_output=True)
        if probe.returncode != 0:
            subprocess.check_call([py, "-m", "pip", "install", "-q", package])
    os.execv(py, [py] + sys.argv)


def cmeel_prefix():
    cands = glob.glob(os.path.join(sys.prefix, "lib", "python*", "site-packages", "cmeel.prefix"))
    if not cands:
        sys.exit("the cmeel prefix of pin is not installed in this venv")
    return cands[0]


def robot_dir():
    return os.path.join(cmeel_prefix(), "share", "example-robot-data", "robots")
