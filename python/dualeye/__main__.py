"""`python3 -m dualeye --version`: the version, printed as `dualeye --version` prints it."""
import argparse

import dualeye

parser = argparse.ArgumentParser(prog="python3 -m dualeye", description=dualeye.__doc__.splitlines()[0])
parser.add_argument("--version", action="version", version=f"dualeye {dualeye.__version__}")
parser.parse_args()
parser.print_help()
