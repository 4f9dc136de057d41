"""Rerun recordings of matches: the field, and every robot's mind. All rerun calls live here.

A match records only when asked (``bdi match --record FILE.rrd``): the match loop checks for a
recorder before calling it, and this module is imported only then. The recorder takes each
frame's report (the true world, the packet, each robot's step and the trace's record of it)
and nothing else. The recorder gathers each
frame's data and sends it in columns (``rr.send_columns``) every ``flush_frames`` frames, which
costs a fraction of one log call per entity per frame.

Entities (rerun's 2D views draw y downward, so y is negated throughout):

* ``field/lines`` (static): walls, goals, centre line and circle, penalty areas, zone bands;
* ``field/ball``, ``field/ball/trail``: the true ball and its last second;
* ``field/robots/<team>/<n>``: each robot's outline pointing its way, in its team's colour,
  labelled, with the mind's state as hover data; ``.../trail``: its last second;
* ``field/vision/ball``, ``field/vision/robots/<team>/<n>``: what the camera reported;
* ``minds/<team>/<n>``: a text log per cycle (justified desires, applicable intentions, the
  selection and whether a reactive rule made it, the running plan and its status, the action);
* ``importance/<team>/<n>/<desire>``: each justified desire's importance, per cycle;
* ``latency/<team>/<n>``: deliberation time per cycle, in milliseconds;
* ``events``: goals, kick-offs, restarts, half time.

Timelines: ``cycle`` (the frame, a sequence) and ``sim_time`` (simulated seconds).
"""

from __future__ import annotations

import math
import os
from collections import defaultdict
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
import rerun as rr
import rerun.blueprint as rrb

from soccersim.config import WorldConfig

from ..executive.agent import Step
from ..executive.geometry import FieldGeometry

if TYPE_CHECKING:
    from .loop import FrameReport

TEAM_COLOURS = {"blue": (60, 120, 255), "yellow": (240, 200, 40)}
BALL_COLOUR = (255, 120, 0)
TRAIL_FRAMES = 30  # one second at 30 fps


def _flip(x: float, y: float) -> tuple[float, float]:
    return (x, -y)


def field_lines(config: WorldConfig) -> tuple[list[list[tuple[float, float]]], list[str]]:
    """The static drawing of the field: polylines and a label for each."""
    f = config.field
    hl, hw, gw, gd = f.half_length, f.half_width, f.goal_width / 2, f.goal_depth
    c = f.corner
    strips: list[list[tuple[float, float]]] = []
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
    geometry = FieldGeometry(f)
    for edge in geometry.band_edges:  # zone bands, as blue sees them
        strips.append([(edge, -hw), (edge, hw)])
        labels.append("zone band")
    third = hw / 3
    for y in (-third, third):
        strips.append([(-hl, y), (hl, y)])
        labels.append("lane")
    return [[_flip(*p) for p in s] for s in strips], labels


def robot_outline(x: float, y: float, theta: float, size: float) -> list[tuple[float, float]]:
    """A closed outline of the chassis with a point at its front: the robot's heading."""
    h = size / 2
    local = [(-h, -h), (h, -h), (h + 0.04, 0.0), (h, h), (-h, h), (-h, -h)]
    c, s = math.cos(theta), math.sin(theta)
    return [_flip(x + c * px - s * py, y + s * px + c * py) for px, py in local]


@dataclass
class _Series:
    """One entity's rows, waiting to be sent."""

    frames: list[int] = field(default_factory=list)
    times: list[float] = field(default_factory=list)
    values: dict[str, list[Any]] = field(default_factory=lambda: defaultdict(list))

    def add(self, frame: int, time: float, **values: Any) -> None:
        self.frames.append(frame)
        self.times.append(time)
        for key, value in values.items():
            self.values[key].append(value)

    def clear(self) -> None:
        self.frames.clear()
        self.times.clear()
        self.values.clear()


def blueprint(agents: list[str]) -> rrb.Blueprint:
    """The default layout: the field, each mind's log, and the latency and importance plots."""
    minds = rrb.Tabs(*[rrb.TextLogView(origin=f"minds/{a}", name=f"mind {a}")
                       for a in agents], name="minds")
    return rrb.Blueprint(
        rrb.Horizontal(
            rrb.Vertical(
                rrb.Spatial2DView(origin="field", name="field"),
                rrb.TextLogView(origin="events", name="events"),
                row_shares=[4, 1]),
            rrb.Vertical(
                minds,
                rrb.TimeSeriesView(origin="latency", name="deliberation latency (ms)"),
                rrb.TimeSeriesView(origin="importance", name="desire importance"),
                row_shares=[2, 1, 1]),
            column_shares=[3, 2]),
        rrb.TimePanel(timeline="sim_time", play_state="following"),
        collapse_panels=True)


def _mind(record: dict[str, Any], step: Step) -> dict[str, str]:
    """What the recording shows of a robot's mind at one cycle: the trace's record of it."""
    selected = record.get("selected")
    return {
        "justified": ", ".join(f"{j['desire']}:{j['importance']}"
                               for j in record.get("justified", [])),
        "applicable": ", ".join(f"{a['plan']}:{a['importance']}@{a['rule']}"
                                for a in record.get("applicable", [])),
        "selected": ("(percept refused)" if step.cycle is None else
                     "nothing" if selected is None else selected["plan"]),
        "reactive": "yes" if record.get("reaction") else "no",
        "running": record.get("running") or "none",
        "status": step.status,
        "action": str(step.action),
        "problem": step.problem,
    }


def _mind_text(mind: dict[str, str]) -> str:
    reactive = " (reactive rule)" if mind["reactive"] == "yes" else ""
    text = (f"selected {mind['selected']}{reactive} | running {mind['running']} "
            f"[{mind['status']}] | action {mind['action']} | justified "
            f"{mind['justified'] or '-'} | applicable {mind['applicable'] or '-'}")
    return text + (f" | {mind['problem']}" if mind["problem"] else "")


def display_available() -> bool:
    return bool(os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY"))


class Recorder:
    """Writes a match to a rerun recording as it is played."""

    def __init__(self, path: Path, config: WorldConfig, agents: list[str],
                 recording_id: str, viewer: bool = False, flush_frames: int = 300) -> None:
        self.path = path
        self.config = config
        self.flush_frames = flush_frames
        path.parent.mkdir(parents=True, exist_ok=True)
        self.rec = rr.RecordingStream("bdi-soccer", recording_id=recording_id)
        self.blueprint = blueprint(agents)
        self.viewer = viewer and display_available()
        if self.viewer:
            self.rec.spawn(default_blueprint=self.blueprint)
            self.rec.set_sinks(rr.FileSink(str(path)), rr.GrpcSink())
        else:
            self.rec.save(str(path), default_blueprint=self.blueprint)
        strips, labels = field_lines(config)
        self.rec.log("field/lines", rr.LineStrips2D(strips, radii=0.004, colors=(200, 200, 200),
                                                     labels=labels, show_labels=False),
                     static=True)
        self.series: dict[str, _Series] = defaultdict(_Series)
        self.kinds: dict[str, str] = {}
        self.trails: dict[str, list[tuple[float, float]]] = defaultdict(list)
        self.desires: dict[str, dict[str, float]] = defaultdict(dict)
        self.pending = 0

    # -- gathering
    def _row(self, path: str, kind: str, frame: int, time: float, **values: Any) -> None:
        self.kinds[path] = kind
        self.series[path].add(frame, time, **values)

    def _trail(self, path: str, frame: int, time: float, point: tuple[float, float],
               colour: tuple[int, int, int]) -> None:
        trail = self.trails[path]
        trail.append(point)
        if len(trail) > TRAIL_FRAMES:
            del trail[0]
        self._row(path + "/trail", "strip", frame, time, strip=[*trail[::3], point],
                  colour=colour)

    def observe(self, report: FrameReport) -> None:
        """Take one frame (called by the match after each step)."""
        frame, now = report.index, report.time
        world = report.world
        ball = world.ball
        point = _flip(ball.x, ball.y)
        self._row("field/ball", "point", frame, now, point=point,
                  radius=self.config.ball.radius, colour=BALL_COLOUR, label="")
        self._trail("field/ball", frame, now, point, BALL_COLOUR)
        size = self.config.robot.size
        poses = {f"{r.team}/{r.number}": r.pose for r in world.robots}
        records = report.records or ({},) * len(report.steps)
        for name, step, record in zip(report.agents, report.steps, records, strict=True):
            team = name.split("/")[0]
            pose = poses[name]
            colour = TEAM_COLOURS[team]
            mind = _mind(record, step)
            self._row(f"field/robots/{name}", "robot", frame, now,
                      strip=robot_outline(pose.x, pose.y, pose.theta, size), colour=colour,
                      label=f"{team[0]}{name.split('/')[1]} {mind['selected']}", **mind)
            self._trail(f"field/robots/{name}", frame, now, _flip(pose.x, pose.y), colour)
            self._row(f"minds/{name}", "text", frame, now, text=_mind_text(mind),
                      level="INFO" if step.cycle is not None else "WARN")
            self._row(f"latency/{name}", "scalar", frame, now, value=step.latency_ms)
            now_justified = {j["desire"]: float(j["importance"])
                             for j in record.get("justified", [])}
            known = self.desires[name]
            known.update(now_justified)
            for desire in known:  # a gap, not a ramp, while a desire is not justified
                self._row(f"importance/{name}/{desire}", "scalar", frame, now,
                          value=now_justified.get(desire, math.nan))
        packet = report.packet
        if packet is not None and self._noisy():
            if packet.ball is not None:
                self._row("field/vision/ball", "point", frame, now,
                          point=_flip(packet.ball.x, packet.ball.y), radius=0.012,
                          colour=(255, 255, 255), label="")
            for r in packet.robots:
                self._row(f"field/vision/robots/{r.team}/{r.number}", "point", frame, now,
                          point=_flip(r.x, r.y), radius=0.015, colour=(255, 255, 255),
                          label="")
        for event in report.events:
            self._row("events", "text", frame, now,
                      text=f"{event.kind}" + (f" {event.team}" if event.team else "")
                      + (f": {event.detail}" if event.detail else ""),
                      level="INFO" if event.kind != "goal" else "WARN")
        self.pending += 1
        if self.pending >= self.flush_frames:
            self.flush()

    def _noisy(self) -> bool:
        v = self.config.vision
        return bool(v.position_noise or v.angle_noise or v.miss_probability or
                    v.drop_probability or v.delay_frames)

    # -- sending
    def flush(self) -> None:
        for path, series in self.series.items():
            if not series.frames:
                continue
            indexes = [rr.TimeColumn("cycle", sequence=series.frames),
                       rr.TimeColumn("sim_time", duration=series.times)]
            v = series.values
            kind = self.kinds[path]
            if kind == "point":
                columns: Any = rr.Points2D.columns(positions=v["point"], radii=v["radius"],
                                                   colors=v["colour"])
            elif kind in ("strip", "robot"):
                columns = rr.LineStrips2D.columns(strips=v["strip"], colors=v["colour"],
                                                  radii=[0.004] * len(series.frames),
                                                  ).partition([1] * len(series.frames))
                if kind == "robot":
                    columns = [*columns, *rr.LineStrips2D.columns(labels=v["label"])]
                    hover = {k: v[k] for k in ("justified", "applicable", "selected",
                                               "reactive", "running", "status", "action")}
                    self.rec.send_columns(path, indexes=indexes,
                                          columns=rr.AnyValues.columns(**hover),  # type: ignore[arg-type]
                                          strict=False)
            elif kind == "text":
                columns = rr.TextLog.columns(text=v["text"], level=v["level"])
            else:
                columns = rr.Scalars.columns(scalars=v["value"])
            self.rec.send_columns(path, indexes=indexes, columns=columns)
            series.clear()
        self.pending = 0

    def close(self) -> None:
        self.flush()
        self.rec.flush()
        self.rec.disconnect()

    def how_to_open(self) -> str:
        if self.viewer:
            return f"Recording: {self.path} (also streamed to the viewer)"
        return f"Recording: {self.path}  (open it with: rerun {self.path})"


def recording_id(blue: str, yellow: str, seed: int) -> str:
    return f"{Path(blue).name}-vs-{Path(yellow).name}-seed{seed}"
