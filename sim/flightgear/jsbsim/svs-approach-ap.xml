<?xml version="1.0"?>
<!-- SVS: a minimal autopilot for JSBSim flying FlightGear's c172p alone
     (scripts/flightgear-e2e.sh): pitch hold (elevator, PID on the pitch error),
     heading hold through a bank command (1 deg of bank per deg of heading error,
     at most 5) and wings-level (aileron, PID on the roll error). With the engine
     not running (svs-fg-props.xml) it holds a steady power-off descent: pitch
     -5 deg, about 59-62 kt, 1,300 ft/min, heading 080, so the native-FDM
     comparison runs over a stable approach instead of a dive. Engaged by
     svs/ap/engaged = 1 (script.xml); JSBSim's own trim cannot be used, it needs
     thrust (udot) that the engine without FlightGear does not give. -->
<system name="svs-approach-ap">
  <property value="-5.0">svs/ap/theta-cmd-deg</property>
  <property value="80.0">svs/ap/psi-cmd-deg</property>
  <property value="0">svs/ap/engaged</property>
  <channel name="svs pitch, heading and roll hold">
    <summer name="svs/ap/theta-error-deg">
      <input> svs/ap/theta-cmd-deg </input>
      <input> -attitude/theta-deg </input>
    </summer>
    <!-- negative: elevator-cmd-norm < 0 raises the nose -->
    <pid name="svs/ap/elevator-pid">
      <input> svs/ap/theta-error-deg </input>
      <kp> -0.08 </kp>
      <ki> -0.02 </ki>
      <kd> -0.03 </kd>
      <clipto> <min> -1 </min> <max> 1 </max> </clipto>
    </pid>
    <summer name="svs/ap/psi-error-deg">
      <input> svs/ap/psi-cmd-deg </input>
      <input> -attitude/psi-deg </input>
    </summer>
    <pure_gain name="svs/ap/phi-cmd-deg">
      <input> svs/ap/psi-error-deg </input>
      <gain> 1.0 </gain>
      <clipto> <min> -5 </min> <max> 5 </max> </clipto>
    </pure_gain>
    <summer name="svs/ap/phi-error-deg">
      <input> svs/ap/phi-cmd-deg </input>
      <input> -attitude/phi-deg </input>
    </summer>
    <pid name="svs/ap/aileron-pid">
      <input> svs/ap/phi-error-deg </input>
      <kp> 0.03 </kp>
      <ki> 0.005 </ki>
      <kd> 0.01 </kd>
      <clipto> <min> -1 </min> <max> 1 </max> </clipto>
    </pid>
    <switch name="svs/ap/elevator-out">
      <default value="0"/>
      <test value="svs/ap/elevator-pid"> svs/ap/engaged eq 1 </test>
      <output> fcs/elevator-cmd-norm </output>
    </switch>
    <switch name="svs/ap/aileron-out">
      <default value="0"/>
      <test value="svs/ap/aileron-pid"> svs/ap/engaged eq 1 </test>
      <output> fcs/aileron-cmd-norm </output>
    </switch>
  </channel>
</system>
