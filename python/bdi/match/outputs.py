"""A match's trace and recording, written off the match loop's path.

The loop hands each frame of a traced or recorded match to a ``MatchOutputs`` as plain data (a
``RecordedFrame``: the world, the camera's packet, the referee's events, and per robot the
trace's line of its step, the beliefs of its model as text and its deliberation time). A
writer process of its own (``python -m bdi.match.outputs``, started before the agents are
compiled, so that its imports, rerun's among them, overlap theirs) takes the frames in batches
over a pipe and does the rest on the machine's other core: the trace's JSON lines and their
compression, and the recording's rows and columns. The loop pays for pickling a batch, not for
writing it. The files are the same as when ``OutputWriter`` writes them in-process: the trace's
bytes do not depend on who wrote them.

What the loop checks before the match: that each output's file can be created (a bad path is
reported before the kick-off); what the writer process reports, if it fails (a full disk), is
raised as the match's error when the loop next hands it a batch, or at the end.
"""

from __future__ import annotations

import contextlib
import os
import pickle
import signal
import struct
import subprocess
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import IO, TYPE_CHECKING, Any, BinaryIO

import clingo

from soccersim.config import WorldConfig
from soccersim.packets import VisionPacket
from soccersim.referee import Event
from soccersim.world import WorldState

from ..errors import BdiError
from ..symbols import SymbolText
from .trace import TraceWriter

if TYPE_CHECKING:
    from .loop import FrameReport
    from .recording import Recorder

#: frames handed to the writer process at once (one pickling and one write to the pipe)
BATCH_FRAMES = 30
_LENGTH = struct.Struct("<I")


@dataclass(frozen=True)
class AgentFrame:
    """One robot at one frame, as the trace and the recording show it."""

    name: str
    record: dict[str, Any]  # the trace's line of its step (trace.StepRecords)
    deliberated: bool  # False when the percept was refused or the solve overran
    beliefs: tuple[str, ...]  # the actual beliefs of its model, printed (empty if not read)
    latency_ms: float  # its deliberation's wall-clock time


@dataclass(frozen=True)
class RecordedFrame:
    """One frame of a match, as plain data (what the writer process is sent; the world, the
    packet and the events only when it is recorded)."""

    index: int
    time: float
    events: tuple[Event, ...]
    world: WorldState | None
    packet: VisionPacket | None
    agents: tuple[AgentFrame, ...]


@dataclass(frozen=True)
class RecordingSpec:
    """What a rerun recording is made from (recording.Recorder's arguments)."""

    path: Path
    config: WorldConfig
    agents: tuple[str, ...]
    recording_id: str
    viewer: bool = False
    flush_frames: int = 300


class FrameText:
    """Turns a frame report into a RecordedFrame, printing each symbol once (SymbolText) and
    each model's beliefs once per model (a robot's model is often the last one's); with
    ``world`` False (a trace alone), only what the trace writes."""

    def __init__(self, text: SymbolText, world: bool = True) -> None:
        self.text = text
        self.world = world
        self._beliefs: dict[str, tuple[tuple[clingo.Symbol, ...], tuple[str, ...]]] = {}

    def _believed(self, name: str, beliefs: tuple[clingo.Symbol, ...] | None,
                  ) -> tuple[str, ...]:
        if not beliefs:
            return ()
        last = self._beliefs.get(name)
        if last is not None and last[0] is beliefs:
            return last[1]
        printed = self.text.all(beliefs)
        self._beliefs[name] = (beliefs, printed)
        return printed

    def __call__(self, report: FrameReport) -> RecordedFrame:
        agents = []
        world = self.world
        for name, step, record in zip(report.agents, report.steps, report.records, strict=True):
            cycle = step.cycle
            beliefs = None if cycle is None or not world else cycle.deliberation.beliefs
            agents.append(AgentFrame(name, record, cycle is not None,
                                     self._believed(name, beliefs), step.latency_ms))
        if not world:
            return RecordedFrame(report.index, report.time, (), None, None, tuple(agents))
        return RecordedFrame(report.index, report.time, report.events, report.world,
                             report.packet, tuple(agents))


class OutputWriter:
    """The trace and the recording of one match, written where it runs (in the writer
    process; in-process where a caller wants it so)."""

    def __init__(self, trace: Path | None, header: dict[str, Any] | None,
                 recording: RecordingSpec | None) -> None:
        self.trace = None if trace is None else TraceWriter(trace, header or {})
        self.recorder: Recorder | None = None
        if recording is not None:
            from .recording import Recorder  # rerun is loaded only to record

            self.recorder = Recorder(recording.path, recording.config, list(recording.agents),
                                     recording.recording_id, viewer=recording.viewer,
                                     flush_frames=recording.flush_frames)

    def frame(self, frame: RecordedFrame) -> None:
        if self.trace is not None:
            for agent in frame.agents:
                self.trace.write(agent.record)
        if self.recorder is not None:
            self.recorder.observe(frame)

    def close(self) -> None:
        try:
            if self.trace is not None:
                self.trace.close()
        finally:
            if self.recorder is not None:
                self.recorder.close()


def display_available() -> bool:
    """Whether a viewer could be shown (a display to show it on)."""
    return bool(os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY"))


def _creatable(path: Path, option: str) -> None:
    """Create ``path`` (empty) now, so that a path that cannot be written is said before the
    match rather than after it."""
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        path.open("wb").close()
    except OSError as exc:
        raise BdiError.single("output", f"{option} {path}: cannot be written "
                                        f"({exc.strerror or exc})") from None


#: the pipe's capacity asked for (Linux's default cap for a user): a few batches wait in it
#: while the writer sends the recording's columns, instead of holding up the match
PIPE_BYTES = 1 << 20


def _widen(pipe: BinaryIO) -> None:
    """Ask for a pipe of PIPE_BYTES where the system allows it (Linux; elsewhere, or past the
    system's cap, the pipe keeps its size: only the writer's lag is absorbed less)."""
    if sys.platform != "linux":
        return
    import fcntl

    with contextlib.suppress(OSError):
        fcntl.fcntl(pipe.fileno(), fcntl.F_SETPIPE_SZ, PIPE_BYTES)


class MatchOutputs:
    """The match loop's side of the writer process: start it, tell it what to write, hand it
    the frames, and wait for it at the end (its error, if it failed, is raised here)."""

    def __init__(self) -> None:
        # the writer's standard error, read if it fails: closed by close() or abandon()
        self._errors: IO[bytes] = tempfile.TemporaryFile()  # noqa: SIM115
        env = dict(os.environ, PYTHONPATH=os.pathsep.join(p for p in sys.path if p))
        self._process = subprocess.Popen(
            [sys.executable, "-m", "bdi.match.outputs"], stdin=subprocess.PIPE,
            stdout=subprocess.DEVNULL, stderr=self._errors, env=env)
        self._pipe: BinaryIO = self._process.stdin  # type: ignore[assignment]
        _widen(self._pipe)
        self._frames: list[RecordedFrame] = []
        self._batch = BATCH_FRAMES
        self._text: FrameText | None = None
        self._closed = False

    def open(self, text: SymbolText, trace: Path | None = None,
             header: dict[str, Any] | None = None, recording: RecordingSpec | None = None,
             batch_frames: int = BATCH_FRAMES) -> None:
        """What to write: a trace (with its header line) and a recording; ``text`` prints the
        frames' symbols (the match's, shared with its trace records)."""
        try:
            if trace is not None:
                _creatable(trace, "--trace")
            if recording is not None:
                _creatable(recording.path, "--record")
            self._text = FrameText(text, world=recording is not None)
            self._batch = max(1, batch_frames)
            self._send(("open", trace, header, recording))
        except BaseException:
            self.abandon()  # a writer that was told nothing to write is not left running
            raise

    def frame(self, report: FrameReport) -> None:
        assert self._text is not None, "MatchOutputs.open first"
        self._frames.append(self._text(report))
        if len(self._frames) >= self._batch:
            self._send(("frames", self._frames))
            self._frames = []

    def close(self) -> None:
        """Hand over the last frames and wait until everything is written."""
        if self._closed:
            return
        self._closed = True
        try:
            if self._frames:
                self._send(("frames", self._frames))
                self._frames = []
        finally:
            with contextlib.suppress(BrokenPipeError):
                self._pipe.close()
            code = self._process.wait()
        if code != 0:
            self._failed()
        self._errors.close()

    def abandon(self) -> None:
        """Stop the writer process without waiting for it (an error left the match)."""
        if not self._closed:
            self._closed = True
            self._process.kill()
            self._process.wait()
            self._errors.close()

    def _send(self, message: tuple[Any, ...]) -> None:
        data = pickle.dumps(message, protocol=pickle.HIGHEST_PROTOCOL)
        try:
            self._pipe.write(_LENGTH.pack(len(data)))
            self._pipe.write(data)
            self._pipe.flush()
        except (BrokenPipeError, ValueError):
            self._closed = True
            self._process.wait()
            self._failed()

    def _failed(self) -> None:
        self._errors.seek(0)
        said = self._errors.read().decode("utf-8", "replace").strip().splitlines()
        self._errors.close()
        reason = said[-1] if said else f"exit code {self._process.returncode}"
        raise BdiError.single("output", f"the writer of the trace and recording stopped: "
                                        f"{reason}")


def serve(stream: BinaryIO) -> int:
    """The writer process: messages from the match until its pipe closes."""
    writer: OutputWriter | None = None
    try:
        while True:
            head = stream.read(_LENGTH.size)
            if len(head) < _LENGTH.size:
                break
            (length,) = _LENGTH.unpack(head)
            kind, *rest = pickle.loads(stream.read(length))
            if kind == "open":
                writer = OutputWriter(*rest)
            elif kind == "frames" and writer is not None:
                for frame in rest[0]:
                    writer.frame(frame)
    except (BdiError, OSError) as exc:
        print(exc, file=sys.stderr)
        return 1
    finally:
        if writer is not None:
            writer.close()
    return 0


if __name__ == "__main__":
    # a Ctrl-C reaches the whole process group: the match stops, then closes the pipe, and
    # this process writes what it was sent before it ends
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    raise SystemExit(serve(sys.stdin.buffer))
