<handexo version="1">
  <Session name="s" device="device.csv" position_unit="ticks"/>
  <Processing name="p" rate="1e9" rms_window="1e300"/>
</handexo>
