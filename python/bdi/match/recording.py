"""Rerun recordings of matches: the field, and every robot's mind. All rerun calls live here.

A match records only when asked (``bdi match --record FILE.rrd``), and this module is imported
only then, by the match's writer process (outputs.py). The recorder takes each frame as plain
data (outputs.RecordedFrame: the true world, the packet, and per robot the trace's record of
its step, its beliefs printed and its deliberation time) and nothing else; it gathers the
rows and sends them in columns (``rr.send_columns``) every ``flush_frames`` frames, which costs
a fraction of one log call per entity per frame.

Entities (rerun's 2D views draw y downward, so y is negated throughout):

* ``field/lines`` (static): walls, goals, centre line and circle, penalty areas;
* ``field/zones`` (static): the zone bands and lanes of the sensorial sub-layer, as blue sees
  them, drawn thinner and in another colour than the markings;
* ``field/ball``, ``field/ball/trail``: the true ball and its last second;
* ``field/robots/<team>/<n>``: each robot's outline pointing its way, in its team's colour,
  with the whole mind as hover data; ``.../trail``: its last second; ``field/labels/...``: its
  number and selected plan, beside it (blue above, yellow below, so that robots in contact do
  not write over each other);
* ``field/vision/ball``, ``field/vision/robots/<team>/<n>``: what the camera reported;
* ``minds/<team>/<n>/mind``: the robot's whole mind at each cycle, as a document that the
  viewer wraps: the selection and the rule that made it, the running plan, its status and the
  action, the justified desires, the applicable intentions, the inferred beliefs and the
  percept; ``minds/<team>/<n>/log/decision`` and ``.../log/desires``: the same in short, a
  text log line per cycle each (a history to scroll);
* ``importance/<team>/<n>/<desire>``: each justified desire's importance, per cycle;
* ``latency/<team>/<n>``: deliberation time per cycle, in milliseconds;
* ``events``: goals, kick-offs, restarts, half time; ``guide``: how to read the minds.

Timelines: ``cycle`` (the frame, a sequence) and ``sim_time`` (simulated seconds).
"""

from __future__ import annotations

import functools
import itertools
import math
from collections import defaultdict
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np
import pyarrow as pa  # type: ignore[import-untyped]  # rerun's columns (rerun-sdk needs it)
import rerun as rr
import rerun.blueprint as rrb

from soccersim.config import RobotConfig, WorldConfig

from ..executive.geometry import FieldGeometry
from .outputs import AgentFrame, RecordedFrame, display_available

TEAM_COLOURS = {"blue": (60, 120, 255), "yellow": (240, 200, 40)}
BALL_COLOUR = (255, 120, 0)
MARKINGS = (200, 200, 200)
ZONES = (70, 140, 120)  # the sensorial sub-layer's grid: not a field marking
TRAIL_FRAMES = 30  # one second at 30 fps
LABEL_OFFSET = 0.12  # m beside the robot its label is drawn at

GUIDE = """\
## Reading a robot's mind

Each robot's tab shows, at the time the cursor is at:

* its **mind**: the plan it selected and the rule that chose it (an intention rule, with
  the importance of its desire, or a reactive rule, which comes before any intention);
  the running plan after the cycle, its status and the basic action sent; the justified
  desires with their importance; the applicable intentions as `plan importance
  (file:line)`, the intention rule they come from; what it infers (its actual beliefs
  beyond the percept and the strict facts); and its percept. A cycle that did not
  deliberate says why (an overrun of the budget, a refused percept).
* a **log** of its decisions and desires, a line per cycle, to scroll back through;
* the importance of each justified desire over the match (a gap while it is not).

The latency plot shows how long each robot's deliberation took. Hover over a robot on the
field for its mind too.
"""


def _flip(x: float, y: float) -> tuple[float, float]:
    return (x, -y)


Strips = list[list[tuple[float, float]]]


def field_lines(config: WorldConfig) -> tuple[Strips, list[str]]:
    """The static drawing of the field's markings: polylines and a label for each."""
    f = config.field
    hl, hw, gw, gd = f.half_length, f.half_width, f.goal_width / 2, f.goal_depth
    c = f.corner
    strips: Strips = []
    labels: list[str] = []
    outline = [(-hl, -hw + c), (-hl + c, -hw), (hl - c, -hw), (hl, -hw + c), (hl, hw - c),
               (hl - c, hw), (-hl + c, hw), (-hl, hw - c), (-hl, -hw + c)]
    strips.append(outline)
    labels.append("walls")
    for side in (-1, 1):
        x0, x1 = side * hl, side * (hl + gd)
        strips.append([(x0, -gw), (x1, -gw), (x1, gw), (x0, gw)])
        labels.append("blue goal" if side < 0 else "yellow goal")
        px = side * (hl - f.penalty_depth)
        pw = f.penalty_width / 2
        strips.append([(side * hl, -pw), (px, -pw), (px, pw), (side * hl, pw)])
        labels.append("penalty area")
    strips.append([(0.0, -hw), (0.0, hw)])
    labels.append("centre line")
    circle = [(f.centre_radius * math.cos(a), f.centre_radius * math.sin(a))
              for a in np.linspace(0, 2 * math.pi, 49)]
    strips.append(circle)
    labels.append("centre circle")
    return [[_flip(*p) for p in s] for s in strips], labels


def zone_lines(config: WorldConfig) -> tuple[Strips, list[str]]:
    """The zone bands and lanes the sensorial sub-layer cuts the field into (blue's view)."""
    f = config.field
    hl, hw = f.half_length, f.half_width
    strips: Strips = [[(edge, -hw), (edge, hw)] for edge in FieldGeometry(f).band_edges]
    labels = ["zone band"] * len(strips)
    for y in (-hw / 3, hw / 3):
        strips.append([(-hl, y), (hl, y)])
        labels.append("lane")
    return [[_flip(*p) for p in s] for s in strips], labels


def robot_outline(x: float, y: float, theta: float, size: float) -> list[tuple[float, float]]:
    """A closed outline of the chassis with a point at its front: the robot's heading."""
    h = size / 2
    local = [(-h, -h), (h, -h), (h + 0.04, 0.0), (h, h), (-h, h), (-h, -h)]
    c, s = math.cos(theta), math.sin(theta)
    return [_flip(x + c * px - s * py, y + s * px + c * py) for px, py in local]


_STRIPS = rr.components.LineStrip2DBatch._ARROW_DATATYPE
_POSITIONS = rr.components.Position2DBatch._ARROW_DATATYPE


def _positions_column(points: list[tuple[float, float]]) -> pa.Array:
    """Points as rerun's column of 2D positions, made at once: rerun's own conversion goes
    point by point."""
    flat = np.fromiter(itertools.chain.from_iterable(points), np.float32, 2 * len(points))
    return pa.FixedSizeListArray.from_arrays(pa.array(flat), type=_POSITIONS)


def _strips_column(strips: list[list[tuple[float, float]]]) -> pa.Array:
    """Line strips as rerun's column of them, made at once (rerun converts strip by strip, a
    fifth of a recording's time)."""
    offsets = np.zeros(len(strips) + 1, np.int32)
    np.cumsum(np.fromiter(map(len, strips), np.int32, len(strips)), out=offsets[1:])
    return pa.ListArray.from_arrays(pa.array(offsets),
                                    _positions_column(list(itertools.chain.from_iterable(strips))),
                                    type=_STRIPS)


#: the columns of each kind of entity, in the order ``Recorder._row`` takes their values
COLUMNS = {"point": ("point", "radius", "colour", "label"), "strip": ("strip", "colour"),
           "robot": ("strip", "colour", "mind"), "text": ("text", "level"),
           "document": ("text",), "scalar": ("value",)}


class _Series:
    """One entity's rows, waiting to be sent: a list per column of its kind."""

    def __init__(self, kind: str) -> None:
        self.kind = kind
        self.frames: list[int] = []
        self.times: list[float] = []
        self.values: dict[str, list[Any]] = {name: [] for name in COLUMNS[kind]}
        self._columns = tuple(self.values.values())

    def add(self, frame: int, time: float, values: tuple[Any, ...]) -> None:
        self.frames.append(frame)
        self.times.append(time)
        for column, value in zip(self._columns, values, strict=True):
            column.append(value)

    def clear(self) -> None:
        self.frames.clear()
        self.times.clear()
        for column in self._columns:
            column.clear()


def blueprint(agents: Sequence[str], duration: float) -> rrb.Blueprint:
    """The default layout, readable at 1600 x 900: the field and the events on the left; on
    the right a tab per robot (its mind, wrapped; a log of its decisions; its desires'
    importance) and the latency of every robot. Plots span the match, kick-off to full time."""
    whole_match = rrb.TimeAxis(view_range=rrb.TimeRange(
        start=rrb.TimeRangeBoundary.absolute(seconds=0.0),
        end=rrb.TimeRangeBoundary.absolute(seconds=duration)))
    log_columns = rrb.TextLogColumns(
        timeline_columns=[rrb.encodings.TimelineColumn("sim_time"),
                          rrb.encodings.TimelineColumn("cycle", visible=False)],
        text_log_columns=[rrb.encodings.TextLogColumn("EntityPath", visible=False),
                          rrb.encodings.TextLogColumn("LogLevel", visible=False),
                          rrb.encodings.TextLogColumn("Body")])
    robots = [rrb.Vertical(
        rrb.TextDocumentView(origin=f"minds/{a}/mind", name=f"mind of {a}"),
        rrb.TextLogView(origin=f"minds/{a}/log", name=f"{a}: decisions, desires",
                        columns=log_columns),
        rrb.TimeSeriesView(origin=f"importance/{a}", name=f"{a}: desire importance",
                           axis_x=whole_match,
                           plot_legend=rrb.PlotLegend(rrb.Corner2D.LeftTop)),
        row_shares=[5, 3, 2], name=a) for a in agents]
    return rrb.Blueprint(
        rrb.Horizontal(
            rrb.Vertical(
                rrb.Spatial2DView(origin="field", name="field"),
                rrb.TextLogView(origin="events", name="events", columns=log_columns),
                row_shares=[5, 1]),
            rrb.Vertical(
                rrb.Tabs(*robots, rrb.TextDocumentView(origin="guide", name="how to read"),
                         name="minds"),
                rrb.TimeSeriesView(origin="latency", name="deliberation latency (ms)",
                                   axis_x=whole_match,
                                   plot_legend=rrb.PlotLegend(rrb.Corner2D.RightTop)),
                row_shares=[5, 1]),
            column_shares=[11, 9]),
        rrb.TimePanel(timeline="sim_time", play_state="following", state="collapsed"),
        collapse_panels=True)


@functools.lru_cache(maxsize=4096)
def _short(rule: str) -> str:
    """``asp/teams/paper/chase.lp:7:1`` as ``chase.lp:7``."""
    path, line = rule.rsplit(":", 2)[:2] if rule.count(":") >= 2 else (rule, "")
    return f"{Path(path).name}:{line}" if line else Path(path).name


def _mind(agent: AgentFrame) -> dict[str, str]:
    """What the recording shows of a robot's mind at one cycle: the trace's record of it, and
    the beliefs of its model; in short (for the log and the label) and whole (the document)."""
    record = agent.record
    selected = record.get("selected")
    status, action = record["status"], record["action"]
    if not agent.deliberated:
        problem = record.get("problem", "")
        decision = f"did not deliberate ({problem})"
        chosen, headline = f"**did not deliberate**: {problem}", "(no cycle)"
    elif selected is None:
        decision = chosen = "selected nothing: no rule applies"
        headline = "-"
    else:
        how = ("reactive rule" if selected["kind"] == "reaction" else
               f"intention {selected['importance']}")
        decision = f"{selected['plan']} ({how}, {_short(selected['rule'])})"
        kind = ("a reactive rule, before any intention" if selected["kind"] == "reaction"
                else f"the intention rule {selected['rule']}, importance "
                     f"{selected['importance']}")
        chosen = f"**selected** `{selected['plan']}`, by {kind}"
        headline = str(selected["plan"])
    running = record.get("running") or "none"
    decision += f" · running {running} [{status}] · {action}"
    justified = ", ".join(f"{j['desire']} {j['importance']}" for j in record.get("justified", []))
    applicable = ", ".join(f"{a['plan']} {a['importance']} ({_short(a['rule'])})"
                           for a in record.get("applicable", []))
    desires = f"desires {justified or 'none'} · intentions " + (", ".join(
        f"{a['plan']} {a['importance']}" for a in record.get("applicable", [])) or "none")
    percept = record["percept"]
    seen = set(percept)
    inferred = ", ".join(f"`{b}`" for b in agent.beliefs if b not in seen) or "nothing"
    perceived = ", ".join(f"`{a}`" for a in percept) or "nothing"
    document = "\n\n".join([
        chosen,
        f"**running** `{running}` ({status}) · **action** `{action}`",
        f"**justified desires**: {justified or 'none'}",
        f"**applicable intentions**: {applicable or 'none'}",
        f"**infers**: {inferred}",
        f"**perceives**: {perceived}"])
    return {"decision": decision, "desires": desires, "document": document,
            "headline": headline}


class Recorder:
    """Writes a match to a rerun recording as it is played."""

    def __init__(self, path: Path, config: WorldConfig, agents: list[str],
                 recording_id: str, viewer: bool = False, flush_frames: int = 300) -> None:
        self.path = path
        self.config = config
        self.flush_frames = flush_frames
        path.parent.mkdir(parents=True, exist_ok=True)
        self.rec = rr.RecordingStream("bdi-soccer", recording_id=recording_id)
        match = config.match
        self.blueprint = blueprint(agents, match.halves * match.half_seconds)
        self.viewer = viewer and display_available()
        if self.viewer:
            self.rec.spawn(default_blueprint=self.blueprint)
            self.rec.set_sinks(rr.FileSink(str(path)), rr.GrpcSink())
        else:
            self.rec.save(str(path), default_blueprint=self.blueprint)
        strips, labels = field_lines(config)
        self.rec.log("field/lines", rr.LineStrips2D(strips, radii=0.004, colors=MARKINGS,
                                                     labels=labels, show_labels=False),
                     static=True)
        strips, labels = zone_lines(config)
        self.rec.log("field/zones", rr.LineStrips2D(strips, radii=0.0015, colors=ZONES,
                                                     labels=labels, show_labels=False),
                     static=True)
        self.rec.log("guide", rr.TextDocument(GUIDE, media_type=rr.MediaType.MARKDOWN),
                     static=True)
        for agent in agents:
            self.rec.log(f"latency/{agent}", rr.SeriesLines(names=agent), static=True)
        self.series: dict[str, _Series] = {}
        self.trails: dict[str, list[tuple[float, float]]] = defaultdict(list)
        self.desires: dict[str, dict[str, float]] = defaultdict(dict)
        self.pending = 0
        self.minds: dict[str, tuple[tuple[Any, ...], dict[str, str]]] = {}

    # -- gathering
    def _row(self, path: str, kind: str, frame: int, time: float, *values: Any) -> None:
        """One row of an entity: the values of its kind's COLUMNS, in their order."""
        series = self.series.get(path)
        if series is None:
            series = self.series[path] = _Series(kind)
        series.add(frame, time, values)

    def _trail(self, path: str, frame: int, time: float, point: tuple[float, float],
               colour: tuple[int, int, int]) -> None:
        trail = self.trails[path]
        trail.append(point)
        if len(trail) > TRAIL_FRAMES:
            del trail[0]
        self._row(path + "/trail", "strip", frame, time, [*trail[::3], point], colour)

    def observe(self, report: RecordedFrame) -> None:
        """Take one frame."""
        frame, now = report.index, report.time
        world = report.world
        assert world is not None, "a recorded frame holds the world"
        ball = world.ball
        point = _flip(ball.x, ball.y)
        self._row("field/ball", "point", frame, now, point, self.config.ball.radius,
                  BALL_COLOUR, "")
        self._trail("field/ball", frame, now, point, BALL_COLOUR)
        robot = self.config.robot
        size = robot.size if isinstance(robot, RobotConfig) else 2 * robot.radius
        poses = {f"{r.team}/{r.number}": r.pose for r in world.robots}
        for agent in report.agents:
            name = agent.name
            team, number = name.split("/")
            pose = poses[name]
            colour = TEAM_COLOURS[team]
            mind = self._mind_of(agent)
            self._row(f"field/robots/{name}", "robot", frame, now,
                      robot_outline(pose.x, pose.y, pose.theta, size), colour, mind["document"])
            side = 1.0 if team == "blue" else -1.0
            self._row(f"field/labels/{name}", "point", frame, now,
                      _flip(pose.x, pose.y + side * LABEL_OFFSET), 0.001, colour,
                      f"{team[0]}{number} {mind['headline']}")
            self._trail(f"field/robots/{name}", frame, now, _flip(pose.x, pose.y), colour)
            level = "INFO" if agent.deliberated else "WARN"
            for part in ("decision", "desires"):
                self._row(f"minds/{name}/log/{part}", "text", frame, now, mind[part], level)
            self._row(f"minds/{name}/mind", "document", frame, now, mind["document"])
            self._row(f"latency/{name}", "scalar", frame, now, agent.latency_ms)
            self._importance(name, agent.record, frame, now)
        packet = report.packet
        if packet is not None and self._noisy():
            if packet.ball is not None:
                self._row("field/vision/ball", "point", frame, now,
                          _flip(packet.ball.x, packet.ball.y), 0.012, (255, 255, 255), "")
            for r in packet.robots:
                self._row(f"field/vision/robots/{r.team}/{r.number}", "point", frame, now,
                          _flip(r.x, r.y), 0.015, (255, 255, 255), "")
        for event in report.events:
            self._row("events", "text", frame, now,
                      f"{event.kind}" + (f" {event.team}" if event.team else "")
                      + (f": {event.detail}" if event.detail else ""),
                      "INFO" if event.kind != "goal" else "WARN")
        self.pending += 1
        if self.pending >= self.flush_frames:
            self.flush()

    def _mind_of(self, agent: AgentFrame) -> dict[str, str]:
        """_mind, made again only when something it shows changed since the robot's last
        frame (most frames a robot perceives, believes and does what it did)."""
        record = agent.record
        key = (agent.deliberated, agent.beliefs,
               *(record.get(k) for k in ("percept", "problem", "status", "action", "selected",
                                         "running", "justified", "applicable")))
        last = self.minds.get(agent.name)
        if last is not None and last[0] == key:
            return last[1]
        mind = _mind(agent)
        self.minds[agent.name] = (key, mind)
        return mind

    def _importance(self, name: str, record: dict[str, Any], frame: int, now: float) -> None:
        """Each desire's importance while it is justified: a gap, not a ramp, while it is
        not; each series is named "team/n desire"."""
        now_justified = {j["desire"]: float(j["importance"])
                         for j in record.get("justified", [])}
        known = self.desires[name]
        for desire in now_justified:
            if desire not in known:
                self.rec.log(f"importance/{name}/{desire}",
                             rr.SeriesLines(names=f"{name} {desire}"), static=True)
        known.update(now_justified)
        for desire in known:
            self._row(f"importance/{name}/{desire}", "scalar", frame, now,
                      now_justified.get(desire, math.nan))

    def _noisy(self) -> bool:
        v = self.config.vision
        return bool(v.position_noise or v.angle_noise or v.miss_probability or
                    v.drop_probability or v.delay_frames)

    # -- sending
    def flush(self) -> None:
        #: the index columns of the rows waiting, by their frames: most entities have a row
        #: at every frame, so most share one pair of columns
        shared: dict[tuple[int, ...], list[rr.TimeColumn]] = {}
        for path, series in self.series.items():
            if not series.frames:
                continue
            frames = tuple(series.frames)
            indexes = shared.get(frames)
            if indexes is None:
                # nanoseconds as rerun rounds a float's seconds, for the whole column at once
                nanos = np.rint(np.asarray(series.times) * 1e9).astype(np.int64)
                indexes = shared[frames] = [
                    rr.TimeColumn("cycle", sequence=series.frames),
                    rr.TimeColumn("sim_time", duration=nanos.astype("timedelta64[ns]"))]
            v, kind = series.values, series.kind
            if kind == "point":
                columns: Any = rr.Points2D.columns(positions=_positions_column(v["point"]),
                                                   radii=v["radius"], colors=v["colour"])
                if any(v["label"]):
                    columns = [*columns, *rr.Points2D.columns(labels=v["label"])]
            elif kind in ("strip", "robot"):
                columns = rr.LineStrips2D.columns(strips=_strips_column(v["strip"]),
                                                  colors=v["colour"],
                                                  radii=[0.004] * len(series.frames),
                                                  ).partition([1] * len(series.frames))
                if kind == "robot":
                    self.rec.send_columns(path, indexes=indexes,
                                          columns=rr.AnyValues.columns(mind=v["mind"]),
                                          strict=False)
            elif kind == "text":
                columns = rr.TextLog.columns(text=v["text"], level=v["level"])
            elif kind == "document":
                columns = rr.TextDocument.columns(
                    text=v["text"], media_type=[rr.MediaType.MARKDOWN] * len(series.frames))
            else:
                columns = rr.Scalars.columns(scalars=v["value"])
            self.rec.send_columns(path, indexes=indexes, columns=columns)
            series.clear()
        self.pending = 0

    def close(self) -> None:
        self.flush()
        self.rec.flush()
        self.rec.disconnect()

