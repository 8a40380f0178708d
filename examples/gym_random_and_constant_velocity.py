"""Drive one CI route through the Gymnasium env twice: a random agent, then the bundled constant-velocity policy.

    pip install -e '.[gym]'
    python examples/gym_random_and_constant_velocity.py [--suite ci] [--route-id ci_00] [--seed 0]

Trains nothing: it shows the env's contract (Dict observation, [T, 2] waypoint action, rewards summing to DS).
"""

from __future__ import annotations

import argparse

import gymnasium
import numpy as np

from policies import make_policy


def episode(env: gymnasium.Env, agent: str, seed: int) -> tuple[float, dict]:
    """Run one episode; returns (sum of rewards, the route's row)."""
    env.reset(seed=seed)
    env.action_space.seed(seed)
    base = env.unwrapped
    policy = make_policy("constant-velocity", {}) if agent == "constant-velocity" else None
    if policy is not None:
        policy.reset(base.harness_route)
    total = 0.0
    while True:
        if policy is not None:
            action = policy.plan(base.harness_observation).waypoints  # float32 [T, 2] ego frame [m]
        else:
            action = env.action_space.sample()  # float32 [T, 2]: random waypoints
        _, reward, terminated, truncated, info = env.step(np.asarray(action, dtype=np.float32))
        total += reward
        if terminated or truncated:
            return total, info["row"]


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--suite", default="ci")
    p.add_argument("--route-id", default="ci_00")
    p.add_argument("--seed", type=int, default=0)
    args = p.parse_args()
    env = gymnasium.make("harness.gym:Route-v0", suite=args.suite, route_id=args.route_id, seed=args.seed)
    try:
        for agent in ("random", "constant-velocity"):
            total, row = episode(env, agent, args.seed)
            print(f"{agent:<18} return {total:7.3f}  DS {row['DS']:6.2f}  RC {row['RC']:6.2f}  IS {row['IS']:.3f}  "
                  f"{row['status']}")
    finally:
        env.close()


if __name__ == "__main__":
    main()
