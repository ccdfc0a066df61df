<handexo version="1">
  <Session name="s" device="device.csv" emg="." position_unit="ticks"/>
</handexo>
