"""The package imports from the build tree and reports the binary's version."""
import os
import subprocess
import sys

import dualeye
from conftest import run_cli


def test_version_is_the_binarys(binary):
    _, stdout, _ = run_cli(binary, "--version")
    assert stdout.strip() == f"dualeye {dualeye.__version__}"


def test_module_version_flag_prints_what_the_binary_prints(binary):
    _, cli, _ = run_cli(binary, "--version")
    done = subprocess.run([sys.executable, "-m", "dualeye", "--version"], capture_output=True, text=True,
                          env=os.environ, timeout=60)
    assert done.returncode == 0, done.stderr
    assert done.stdout == cli


def test_exceptions_are_the_documented_kinds():
    assert issubclass(dualeye.UsageError, ValueError)
    assert issubclass(dualeye.InputError, RuntimeError)
