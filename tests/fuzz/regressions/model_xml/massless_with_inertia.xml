<handexo version="1">
  <Body name="b" mass="0" inertia="1 1 1 0 0 0"/>
  <PinJoint name="j" parent="ground" child="b"/>
</handexo>
