<?xml version="1.0" encoding="UTF-8"?>
<!-- The ego's vehicle type, loaded with every simulation (harness/sumo/world.py).
     SUMO teleports a vehicle that has waited longer than time-to-teleport (120 s for the
     background traffic, to dissolve gridlocks); the ego must never be teleported (SPEC §2):
     a teleported ego "crosses" the red light it waited at, or leaves the network. -->
<additional>
    <vType id="ego_type" timeToTeleport="-1" timeToTeleportBidi="-1"/>
</additional>
