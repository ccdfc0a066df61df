<?xml version="1.0" encoding="UTF-8"?>
<!-- A session synthesized by handexo synth-session (seed 1, see synthesis.json) from simulation.csv. Process it with
       handexo process session.xml --out DIR -->
<handexo version="1">
    <Session name="session" device="device.csv" emg="" position_unit="ticks" emg_channels="FDI EI FDS EDC"/>
    <Processing name="processing"/>
</handexo>
