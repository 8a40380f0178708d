"""autopilot: the privileged expert. SUMO's own driver model drives the ego on its route."""

from __future__ import annotations

import numpy as np

from harness import Observation, Plan, RouteInfo


class AutopilotPolicy:
    privileged = True  # the harness lets SUMO drive; plan() is never asked for

    def reset(self, route: RouteInfo) -> None:
        pass

    def plan(self, obs: Observation) -> Plan:
        return Plan(np.zeros((8, 2), dtype=np.float32))
