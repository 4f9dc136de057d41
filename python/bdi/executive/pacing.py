"""Command pacing: a robot's basic actions handed to the command server no faster than the link
carries them (section 3.1: the command server's rate is bounded by the infrared link)."""

from __future__ import annotations

from soccersim.actions import STOP, Command


class CommandPacer:
    """A changed action goes as soon as the link is free again, the same action again only to
    keep the robot's watchdog quiet. (Offering every frame would only fill the link's waiting
    slot.)"""

    def __init__(self, rate: float, keepalive: float) -> None:
        self.interval = 1.0 / rate
        self.keepalive = keepalive
        self.last: Command | None = None
        self.sent_at = -1e9

    def offer(self, action: Command, now: float) -> bool:
        since = now - self.sent_at
        if since < self.interval - 1e-9:
            return False
        if action == self.last and since < self.keepalive:
            return False
        self.last, self.sent_at = action, now
        return True

    def reset(self, now: float) -> None:
        """At a restart the command server has stopped the robot: a stop need not be sent,
        and a new action may go at once."""
        self.last, self.sent_at = STOP, now - self.interval
