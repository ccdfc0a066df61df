<?xml version="1.0"?>
<!-- A rigid pendulum on a pin, for checking an installation: `handexo validate models/pendulum.xml`.
     Frames: ground y up, gravity along -y; the pin axis is ground z. -->
<handexo version="1">
  <Gravity name="gravity" acceleration="0 -9.80665 0"/>
  <Body name="bob" mass="1" center_of_mass="0 -0.5 0" inertia="0.001 0.001 0.001 0 0 0"/>
  <PinJoint name="swing" parent="ground" child="bob" axis="0 0 1" default_value_deg="30"
            range_min_deg="-180" range_max_deg="180"/>
  <Marker name="tip" body="bob" location="0 -1 0"/>
</handexo>
