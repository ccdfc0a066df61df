<handexo version="1">
  <Body name="b" mass="1" inertia="1 1 1 0 0 0"/>
  <LoadSharing name="l" max_iterations="1e300"/>
</handexo>
