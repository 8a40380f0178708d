"""futurex-sumo: closed-loop evaluation of driving planners on SUMO.

Public API for plug-in policies: ``Observation``, ``Plan``, ``Policy``, ``RouteInfo``.
"""

from harness.api import Observation, Plan, PlanError, Policy, RouteInfo

__all__ = ["Observation", "Plan", "PlanError", "Policy", "RouteInfo"]
__version__ = "0.1.0"
