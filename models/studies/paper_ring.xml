<?xml version="1.0"?>
<!-- paper.xml with the virtual mass on the ring's path (paper_admittance_ring.xml,
     RingAdmittanceController) instead of free in 3D: the paper does not say which. The same
     cases, masses and gains, the passive case unchanged.
       handexo paper --sweep models/studies/paper_ring.xml --out DIR
       handexo sweep models/studies/paper_ring.xml --out DIR -->
<handexo version="1">
  <Sweep name="paper" study="paper_admittance_ring.xml">
    <Case name="passive" study="paper_passive.xml"/>
    <!-- Fig. 8a: m = 0.1 kg, kp = 0.1, 1, 2 (oscillation at 2) -->
    <Case name="m0.1_kp0.1" set="controller.m=0.1; controller.kp=0.1"/>
    <Case name="m0.1_kp1" set="controller.m=0.1; controller.kp=1"/>
    <Case name="m0.1_kp2" set="controller.m=0.1; controller.kp=2"/>
    <!-- Fig. 8b: m = 0.01 kg, kp = 0.1, 0.5, 1 and one above 1 (oscillation) -->
    <Case name="m0.01_kp0.1" set="controller.m=0.01; controller.kp=0.1"/>
    <Case name="m0.01_kp0.5" set="controller.m=0.01; controller.kp=0.5"/>
    <Case name="m0.01_kp1" set="controller.m=0.01; controller.kp=1"/>
    <Case name="m0.01_kp1.5" set="controller.m=0.01; controller.kp=1.5"/>
    <!-- Fig. 9: kp = 1, m = 0.01, 0.1 (above), 1 and 10 kg (resistance) -->
    <Case name="m1_kp1" set="controller.m=1; controller.kp=1"/>
    <Case name="m10_kp1" set="controller.m=10; controller.kp=1"/>
  </Sweep>
</handexo>
