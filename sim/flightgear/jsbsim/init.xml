<?xml version="1.0"?>
<!-- latitude is geocentric (JSBSim's default): 21.95 gc = 22.08 geodetic -->
<initialize name="phli-approach">
  <latitude unit="DEG"> 21.95 </latitude>
  <longitude unit="DEG"> -159.45 </longitude>
  <altitude unit="FT"> 2500 </altitude>
  <vc unit="KTS"> 90 </vc>
  <psi unit="DEG"> 80 </psi>
  <gamma unit="DEG"> -3 </gamma>
  <running> -1 </running>
</initialize>
