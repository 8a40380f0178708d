"""DAgger-style hand-over schedule for data collection (issue 4: covariate shift).

A learner policy drives the ego for a random while, then SUMO's driver model (the autopilot)
takes over from exactly the state the learner left it in and drives ``expert_s``; then the
learner again, and so on. Frames whose next T · 0.5 s were driven by the autopilot get the
autopilot's poses as labels: expert answers in the states the learner itself reaches (too fast
into a turn, too close to a leader), which plain behaviour cloning never sees. Pure code; the
episode loop (harness.run.episode) asks ``expert_drives(t)`` every tick.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class HandoverSchedule:
    """Alternating learner / expert windows [s] from the ego's insertion on, seeded."""

    learner_min_s: float = 2.0  # [s] shortest learner window
    learner_max_s: float = 5.0  # [s] longest learner window (uniform in between)
    expert_s: float = 6.0  # [s] expert window: T · 0.5 s of labels + up to 2 s of takeover frames
    seed: int = 0

    def __post_init__(self) -> None:
        if not 0.0 < self.learner_min_s <= self.learner_max_s:
            raise ValueError(f"HandoverSchedule needs 0 < learner_min_s <= learner_max_s, got "
                             f"{self.learner_min_s}, {self.learner_max_s}")
        if self.expert_s <= 0.0:
            raise ValueError(f"HandoverSchedule.expert_s must be > 0, got {self.expert_s}")

    def switch_times(self, until_s: float) -> np.ndarray:
        """float64 [S] times [s] at which control changes hands, up to ``until_s``; the learner
        drives first, so the expert drives from switch_times[0] to switch_times[1], and so on."""
        rng = np.random.default_rng(self.seed)
        out: list[float] = []
        t = 0.0
        while t <= until_s:
            t += float(rng.uniform(self.learner_min_s, self.learner_max_s))
            out.append(t)
            t += self.expert_s
            out.append(t)
        return np.asarray(out, dtype=np.float64)


def expert_drives(switches: np.ndarray, t: float) -> bool:
    """True when the expert has the ego at time ``t`` [s] (an odd number of switches passed)."""
    return bool(np.searchsorted(switches, t, side="right") % 2 == 1)


def expert_steps(expert_ticks: np.ndarray, every: int) -> np.ndarray:
    """bool [F]: the motion from saved frame j to j + 1 (ticks j·every … (j+1)·every − 1) was
    all driven by the expert. expert_ticks: bool [N] per simulated tick; F = ceil(N / every).
    The last, partial, group counts only the ticks that exist."""
    x = np.asarray(expert_ticks, dtype=bool)  # [N]
    n = len(x)
    f = -(-n // every)
    pad = np.ones(f * every, dtype=bool)
    pad[:n] = x
    return np.asarray(pad.reshape(f, every).all(axis=1))  # [F]
