<?xml version="1.0"?>
<output name="truth.csv" type="CSV" rate="10">
  <property> position/lat-geod-deg </property>
  <property> position/long-gc-deg </property>
  <property> position/h-sl-ft </property>
  <property> position/h-agl-ft </property>
  <property> attitude/phi-deg </property>
  <property> attitude/theta-deg </property>
  <property> attitude/psi-deg </property>
  <property> aero/alpha-deg </property>
  <property> aero/beta-deg </property>
  <property> velocities/vc-kts </property>
  <property> velocities/vtrue-kts </property>
  <property> velocities/h-dot-fps </property>
  <property> velocities/v-north-fps </property>
  <property> velocities/v-east-fps </property>
</output>
