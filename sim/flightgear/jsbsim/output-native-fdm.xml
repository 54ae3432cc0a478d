<?xml version="1.0"?>
<output name="localhost" type="FLIGHTGEAR" port="5501" protocol="UDP" rate="10"/>
