<?xml version="1.0"?>
<!-- latitude is geocentric (JSBSim's default): 21.95 gc = 22.08 geodetic.
     The power-off descent svs-approach-ap.xml holds (pitch -5 deg, wings level,
     heading 080): 62 kt, flight path -11.5 deg, angle of attack 6.6 deg, so the
     run starts on it instead of settling into it. -->
<initialize name="phli-approach">
  <latitude unit="DEG"> 21.95 </latitude>
  <longitude unit="DEG"> -159.45 </longitude>
  <altitude unit="FT"> 2500 </altitude>
  <vc unit="KTS"> 62 </vc>
  <psi unit="DEG"> 80 </psi>
  <gamma unit="DEG"> -11.5 </gamma>
  <alpha unit="DEG"> 6.6 </alpha>
  <running> -1 </running>
</initialize>
