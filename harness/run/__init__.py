"""Running route runs: the episode loop, route jobs, the local / Ray runners, DAgger hand-overs and the planner process."""
