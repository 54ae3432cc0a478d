<?xml version="1.0"?>
<!-- SVS: JSBSim alone flying FlightGear's c172p near Kauai and sending FlightGear
     native FDM (output-native-fdm.xml) plus its own values as CSV (output-truth-csv.xml)
     for scripts/flightgear-e2e.sh. Untrimmed (the trim does not converge with the
     stubbed FlightGear properties of svs-fg-props.xml): the aircraft pitches down
     into a steep dive within 20 s, which exercises the codec over a wide range of
     attitudes; it is not a model of an approach. -->
<runscript name="SVS: c172p near Kauai, native FDM out">
  <use aircraft="c172p" initialize="init"/>
  <run start="0" end="30" dt="0.008333">
    <event name="throttle">
      <condition> simulation/sim-time-sec ge 0.0 </condition>
      <set name="fcs/throttle-cmd-norm" value="0.6"/>
      <set name="fcs/mixture-cmd-norm" value="1.0"/>
      <set name="fcs/elevator-cmd-norm" value="-0.05"/>
    </event>
    <event name="bank">
      <condition> simulation/sim-time-sec ge 10.0 </condition>
      <set name="fcs/aileron-cmd-norm" value="0.05"/>
    </event>
  </run>
</runscript>
