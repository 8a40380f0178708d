"""Where a driving score went: the DS points each infraction class and the unfinished route cost (pure).

DS = RC × IS with IS = Π p_e × the outside-lanes factor (the product dialects: longest6, leaderboard-1.0 and -2.0;
``harness.metrics.scoring``). Forgiving a class X of events (say, collisions with background vehicles) divides
IS by Π_{e ∈ X} p_e, RC held: DS_X = min(RC × IS / Π_{e ∈ X} p_e, 100). The *cost* of X in one route run is
DS_X − DS. Beside the event classes:

- ``outside_route_lanes``: the outside-lanes factor, IS / Π_e p_e (every event's penalty);
- ``incomplete:<termination>``: finishing the route at the IS it had, 100 × IS − DS (for a run that ended early:
  blocked, timed out, left its route; ``incomplete:failed`` for a run that failed);
- ``everything``: a perfect run's 100 − DS.

Costs are not additive (DS is a product: two collisions of 0.6 cost 64 points together, 40 each alone), so each
is "what this alone gives back". A collision's class names the other actor's origin from its id: ``scn_<kind>_*``
a scripted scenario's actor (with the scenario's kind), ``bg_*`` background traffic (``harness.sumo``'s naming).
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass

from harness.metrics.scoring import COMBINE_PRODUCT, get_profile
from harness.report.rows import InfractionRow, RouteRow, group_infractions

COLLISION_KINDS = ("collisions_pedestrian", "collisions_vehicle", "collisions_layout")
SCRIPTED_PREFIX = "scn_"  # harness.sumo.scenarios names its actors scn_<scenario kind>_<n>
ORIGINS = ((SCRIPTED_PREFIX, "scripted"), ("bg_", "background"))  # actor id prefix -> origin
EVERYTHING = "everything"
OUTSIDE = "outside_route_lanes"


def event_class(event: InfractionRow) -> str:
    """``kind`` for a non-collision event; for a collision, by the other actor's id, ``kind:background``,
    ``kind:scripted_<scenario>`` (``scn_lead_4``: ``scripted_lead``, the lead-brake scenario's car) or
    ``kind:other``."""
    if event.kind not in COLLISION_KINDS:
        return event.kind
    origin = next((name for prefix, name in ORIGINS if event.actor_id.startswith(prefix)), "other")
    if origin == "scripted":
        origin += "_" + event.actor_id[len(SCRIPTED_PREFIX):].rsplit("_", 1)[0]
    return f"{event.kind}:{origin}"


@dataclass(frozen=True)
class RunAttribution:
    """One route run: its scores and, per class, its events and the DS it would have with that class forgiven."""

    route_id: str
    seed: int
    ds: float  # [0-100]
    rc: float  # [0-100]
    is_: float  # [0-1]
    events: Mapping[str, int]  # class -> count
    forgiven_ds: Mapping[str, float]  # class -> DS with that class forgiven [0-100]

    def cost(self, cls: str) -> float:
        """DS points class ``cls`` cost this run (0 when it has none)."""
        return self.forgiven_ds.get(cls, self.ds) - self.ds


def attribute_run(row: RouteRow, events: Sequence[InfractionRow]) -> RunAttribution:
    """The attribution of one route run from its routes.csv row and its infractions.csv rows."""
    profile = get_profile(row.scoring)
    if profile.combine != COMBINE_PRODUCT:
        raise ValueError(f"route {row.route_id} seed {row.seed}: scoring {row.scoring!r} combines penalties as "
                         f"{profile.combine!r}; score attribution needs a product dialect")
    for e in events:
        if (e.route_id, e.seed) != (row.route_id, row.seed):
            raise ValueError(f"infraction of {e.route_id} seed {e.seed} given for {row.route_id} seed {row.seed}")
    rc, is_, ds = row.RC, row.IS, row.DS
    counts: dict[str, int] = {}
    factor: dict[str, float] = {}
    for e in events:
        if e.kind == OUTSIDE or not e.penalty < 1.0:  # outside lanes enters as the residual factor, below
            continue
        cls = event_class(e)
        counts[cls] = counts.get(cls, 0) + 1
        factor[cls] = factor.get(cls, 1.0) * e.penalty
    forgiven = {cls: min(rc * is_ / f, 100.0) for cls, f in factor.items()}
    penalties = math.prod(factor.values())
    outside = is_ / penalties if penalties > 0.0 else 1.0
    if outside < 1.0 - 1e-9:
        counts[OUTSIDE] = 1
        forgiven[OUTSIDE] = min(rc * penalties, 100.0)
    if row.termination != "completed" and rc < 100.0:
        cls = f"incomplete:{row.termination or 'failed'}"
        counts[cls] = 1
        forgiven[cls] = 100.0 * is_
    forgiven[EVERYTHING] = 100.0
    counts[EVERYTHING] = 1
    return RunAttribution(row.route_id, row.seed, ds, rc, is_, counts, forgiven)


def attribute_runs(rows: Iterable[RouteRow], events: Iterable[InfractionRow]) -> list[RunAttribution]:
    """Every run of ``rows``, each with its own events."""
    by_run = group_infractions(events)
    return [attribute_run(r, by_run.get((r.route_id, r.seed), [])) for r in rows]


@dataclass(frozen=True)
class ClassCost:
    """One class over a set of runs."""

    cls: str
    runs_with: int  # runs that have at least one event of the class
    events_per_run: float  # mean count over all runs
    mean_cost: float  # [DS points] mean over all runs of DS with the class forgiven − DS


def summarise(runs: Sequence[RunAttribution]) -> list[ClassCost]:
    """Per class, over ``runs`` (all runs count, those without the class at cost 0); costliest first,
    ``everything`` last."""
    if not runs:
        return []
    classes = sorted({c for r in runs for c in r.events if c != EVERYTHING})
    out = [ClassCost(c, sum(1 for r in runs if r.events.get(c, 0) > 0),
                     sum(r.events.get(c, 0) for r in runs) / len(runs),
                     sum(r.cost(c) for r in runs) / len(runs)) for c in classes]
    out.sort(key=lambda c: (-c.mean_cost, c.cls))
    return out + [ClassCost(EVERYTHING, len(runs), 1.0, sum(r.cost(EVERYTHING) for r in runs) / len(runs))]
