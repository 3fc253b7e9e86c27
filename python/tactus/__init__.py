"""tactus: drive the tactus controller (tactusd) from Python.

    import tactus
    with tactus.Client() as hand:
        hand.enable()
        hand.acquire()

`tactus.Client` (client.py), the LCM types (`tactus.types`, generated when the package is
built), `tactus.log` (an .lcmlog as pandas DataFrames, and as a report folder),
`tactus.report` (the report folder of a run) and `tactus.native` (the library in process).
docs/python.md in the repository. Names load on first use, so `tactus.report` needs only
matplotlib.
"""
import importlib

__version__ = "0.2.0"

_LAZY = {name: "client" for name in ("Client", "Status", "Event", "Ack", "CommandRefused",
                                     "NoAnswer", "TactusError", "DEFAULT_URL")}
_LAZY.update({name: "types" for name in ("COMMAND_KINDS", "REJECT_CODES", "STATES")})
__all__ = sorted(_LAZY)


def __getattr__(name):
    module = _LAZY.get(name)
    if module is None:
        raise AttributeError(f"module 'tactus' has no attribute {name!r}")
    return getattr(importlib.import_module(f".{module}", __name__), name)
