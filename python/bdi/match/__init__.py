"""Matches (specs/executive.md, "The deliberative cycle in a match"):

* ``loop``: the match loop and the frame report;
* ``teams``: team folders and their role files;
* ``trace``: the trace's writer and reader, and the one serialisation of a step;
* ``outputs``: the writer process that writes the trace and the recording off the loop's path;
* ``recording``: rerun recordings (imported only to record, by the writer process);
* ``faults``: fault injection, installed into the world and the agents by the match;
* ``summary``: the result of a match and its summary text.
"""

from .faults import Faults
from .loop import FrameReport, Match, MatchOptions, play
from .summary import AgentSummary, MatchResult, fault_counters, summary_text

__all__ = ["AgentSummary", "Faults", "FrameReport", "Match", "MatchOptions", "MatchResult",
           "fault_counters", "play", "summary_text"]
