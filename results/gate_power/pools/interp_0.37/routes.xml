<?xml version='1.0' encoding='utf-8'?>
<routes>
  <route id="3" town="Town01">
    <waypoint x="11.5" y="128.25" z="0.0" />
    <waypoint x="61.5" y="128.25" z="0.0" />
    <waypoint x="111.5" y="128.25" z="0.0" />
    <waypoint x="161.5" y="128.25" z="0.0" />
    <waypoint x="211.5" y="128.25" z="0.0" />
    <waypoint x="261.5" y="128.25" z="0.0" />
    <waypoint x="311.5" y="128.25" z="0.0" />
  </route>
</routes>
