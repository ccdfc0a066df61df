<handexo version="1">
  <Body name="b" mass="1" inertia="1 1 1 0 0 0"/>
  <PinJoint name="j" parent="ground" child="b" axis="1e300 0 0"/>
</handexo>
