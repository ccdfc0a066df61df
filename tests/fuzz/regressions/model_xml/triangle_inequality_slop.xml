<handexo version="1">
  <Body name="b" mass="1" inertia="1 1 2.0000001 0 0 0"/>
  <PinJoint name="j" parent="ground" child="b"/>
</handexo>
