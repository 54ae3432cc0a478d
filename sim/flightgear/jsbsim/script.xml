<?xml version="1.0"?>
<!-- SVS: JSBSim alone flying FlightGear's c172p near Kauai and sending FlightGear
     native FDM (output-native-fdm.xml) plus its own values as CSV (output-truth-csv.xml)
     for scripts/flightgear-e2e.sh. A steady power-off descent from 2,500 ft, held by
     svs-approach-ap.xml from the first step (init.xml starts on it): pitch -5 deg,
     wings level, heading 080, about 60 kt and 1,300 ft/min, so the comparison of the
     decoded stream with JSBSim's own values is over a stable approach. -->
<runscript name="SVS: c172p near Kauai, steady descent, native FDM out">
  <use aircraft="c172p" initialize="init"/>
  <run start="0" end="30" dt="0.008333">
    <event name="approach">
      <condition> simulation/sim-time-sec ge 0.0 </condition>
      <set name="fcs/throttle-cmd-norm" value="0.0"/>
      <set name="fcs/mixture-cmd-norm" value="1.0"/>
      <set name="svs/ap/engaged" value="1"/>
    </event>
  </run>
</runscript>
