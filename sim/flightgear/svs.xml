<?xml version="1.0"?>
<!--
 SVS generic-protocol output for FlightGear (docs/protocols/flightgear.md).
 Install: copy this file into the Protocol folder of FG_ROOT, then start
 fgfs with the option generic=socket,out,30,127.0.0.1,5500,udp,svs
 (see the docs page for the full command line).
 One line per datagram, 15 comma-separated numbers; the order below is the
 order datalink/src/flightgear.cpp decodes (a test checks both agree).
 Position is sent as double (a float longitude is only good to about 1.5 m).
 Vertical speed is sent in ft/min (the property is ft/s, scaled by factor);
 the baro setting in hPa (the property is inHg, scaled by factor).
 No double hyphen may appear inside an XML comment: write option names
 without their leading dashes here.
-->
<PropertyList>
 <generic>
  <output>
   <binary_mode>false</binary_mode>
   <line_separator>newline</line_separator>
   <var_separator>,</var_separator>
   <chunk>
    <name>latitude</name>
    <type>double</type>
    <format>%.8f</format>
    <node>/position/latitude-deg</node>
   </chunk>
   <chunk>
    <name>longitude</name>
    <type>double</type>
    <format>%.8f</format>
    <node>/position/longitude-deg</node>
   </chunk>
   <chunk>
    <name>altitude_ft</name>
    <type>double</type>
    <format>%.2f</format>
    <node>/position/altitude-ft</node>
   </chunk>
   <chunk>
    <name>agl_ft</name>
    <type>float</type>
    <format>%.1f</format>
    <node>/position/altitude-agl-ft</node>
   </chunk>
   <chunk>
    <name>pitch</name>
    <type>float</type>
    <format>%.3f</format>
    <node>/orientation/pitch-deg</node>
   </chunk>
   <chunk>
    <name>roll</name>
    <type>float</type>
    <format>%.3f</format>
    <node>/orientation/roll-deg</node>
   </chunk>
   <chunk>
    <name>heading_true</name>
    <type>float</type>
    <format>%.3f</format>
    <node>/orientation/heading-deg</node>
   </chunk>
   <chunk>
    <name>ias_kt</name>
    <type>float</type>
    <format>%.1f</format>
    <node>/velocities/airspeed-kt</node>
   </chunk>
   <chunk>
    <name>vertical_speed_fpm</name>
    <type>float</type>
    <format>%.1f</format>
    <node>/velocities/vertical-speed-fps</node>
    <factor>60</factor>
   </chunk>
   <chunk>
    <name>ground_speed_kt</name>
    <type>float</type>
    <format>%.1f</format>
    <node>/velocities/groundspeed-kt</node>
   </chunk>
   <chunk>
    <name>track</name>
    <type>float</type>
    <format>%.3f</format>
    <node>/orientation/track-deg</node>
   </chunk>
   <chunk>
    <name>alpha</name>
    <type>float</type>
    <format>%.3f</format>
    <node>/orientation/alpha-deg</node>
   </chunk>
   <chunk>
    <name>sideslip</name>
    <type>float</type>
    <format>%.3f</format>
    <node>/orientation/side-slip-deg</node>
   </chunk>
   <chunk>
    <name>tas_kt</name>
    <type>float</type>
    <format>%.1f</format>
    <node>/instrumentation/airspeed-indicator/true-speed-kt</node>
   </chunk>
   <chunk>
    <name>baro_hpa</name>
    <type>float</type>
    <format>%.2f</format>
    <node>/instrumentation/altimeter/setting-inhg</node>
    <factor>33.8638866667</factor>
   </chunk>
  </output>
 </generic>
</PropertyList>
