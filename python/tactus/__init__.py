"""tactus: drive the tactus controller (tactusd) from Python.

    import tactus
    with tactus.Client() as hand:
        hand.enable()
        hand.acquire()

`tactus.Client` (client.py), the LCM types (`tactus.types`, generated when the package is
built), and `tactus.log` (an .lcmlog as pandas DataFrames). docs/python.md in the repository.
"""
from .client import (DEFAULT_URL, Ack, Client, CommandRefused, Event, NoAnswer, Status,
                     TactusError)
from .types import COMMAND_KINDS, REJECT_CODES, STATES

__version__ = "0.2.0"
__all__ = ["Client", "Status", "Event", "Ack", "CommandRefused", "NoAnswer", "TactusError",
           "DEFAULT_URL", "COMMAND_KINDS", "REJECT_CODES", "STATES"]
