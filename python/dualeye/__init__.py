"""dualeye: stereo model-based pose tracking of a coloured-sphere marker, and its docking simulation.

The compiled module _dualeye holds everything; docs/python.md describes the API. Units are in the names
(_mm, _deg, _s, _px); a transform T_a_b maps points of frame b into frame a.
"""
from ._dualeye import *  # noqa: F401,F403  (the whole API)
from ._dualeye import __version__  # a star import leaves dunder names out
