"""The planner process: the wire format (``wire``), the child loop (``child``) and the parent's ``RemotePolicy`` (``remote``)."""
