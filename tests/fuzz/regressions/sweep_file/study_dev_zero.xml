<handexo version="1">
  <Sweep name="g" study="/dev/zero">
    <Axis parameter="controller.kp" values="1 2"/>
  </Sweep>
</handexo>
