"""rrrt: retraction-based RRT planning on exact geometry, from Python.

The compiled module rrrt._rrrt holds everything; this package hands its
names on (help(rrrt) documents them) and carries the type stubs."""
from . import _rrrt
from ._rrrt import *  # noqa: F401,F403

__doc__ = _rrrt.__doc__
__version__ = _rrrt.__version__
__revision__ = _rrrt.__revision__
__all__ = [name for name in dir(_rrrt) if not name.startswith("_")]
