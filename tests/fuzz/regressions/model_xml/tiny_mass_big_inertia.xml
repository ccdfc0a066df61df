<handexo version="1">
  <Body name="b" mass="1e-12" inertia="1e4 1e4 1e4 0 0 0"/>
  <PinJoint name="j" parent="ground" child="b"/>
</handexo>
