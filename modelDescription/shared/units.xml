<?xml version="1.0" encoding="UTF-8"?>
<!-- Every unit any of our FMUs may use. build.rs copies into each modelDescription.xml
     exactly the units that model references (unit or displayUnit). SI base-unit exponents. -->
<UnitDefinitions>
  <Unit name="m"><BaseUnit m="1"/><DisplayUnit name="mm" factor="1000"/></Unit>
  <Unit name="m/s"><BaseUnit m="1" s="-1"/><DisplayUnit name="mm/s" factor="1000"/><DisplayUnit name="km/h" factor="3.6"/></Unit>
  <Unit name="m/s2"><BaseUnit m="1" s="-2"/><DisplayUnit name="g" factor="0.10197162129779283"/></Unit>
  <Unit name="m/s3"><BaseUnit m="1" s="-3"/></Unit>
  <!-- VDV (ISO 2631-1 6.3.2): no BaseUnit, FMI 2.0 exponents are integers -->
  <Unit name="m/s1.75"/>
  <!-- MSDV (ISO 2631-1 Annex D) and the rotational VDV: no BaseUnit, as m/s1.75 -->
  <Unit name="m/s1.5"/>
  <Unit name="rad/s1.75"/>
  <Unit name="kg"><BaseUnit kg="1"/></Unit>
  <Unit name="kg.m2"><BaseUnit kg="1" m="2"/></Unit>
  <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/><DisplayUnit name="kN" factor="0.001"/></Unit>
  <Unit name="N/m"><BaseUnit kg="1" s="-2"/><DisplayUnit name="kN/m" factor="0.001"/></Unit>
  <Unit name="N/m2"><BaseUnit kg="1" m="-1" s="-2"/></Unit>
  <Unit name="N.s/m"><BaseUnit kg="1" s="-1"/><DisplayUnit name="kN.s/m" factor="0.001"/></Unit>
  <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/><DisplayUnit name="kN.m" factor="0.001"/></Unit>
  <Unit name="N.m/rad"><BaseUnit kg="1" m="2" s="-2" rad="-1"/><DisplayUnit name="kN.m/rad" factor="0.001"/></Unit>
  <Unit name="N.m.s/rad"><BaseUnit kg="1" m="2" s="-1" rad="-1"/></Unit>
  <Unit name="rad"><BaseUnit rad="1"/><DisplayUnit name="deg" factor="57.29577951308232"/></Unit>
  <Unit name="rad/s"><BaseUnit rad="1" s="-1"/><DisplayUnit name="deg/s" factor="57.29577951308232"/></Unit>
  <Unit name="rad/s2"><BaseUnit rad="1" s="-2"/><DisplayUnit name="deg/s2" factor="57.29577951308232"/></Unit>
  <Unit name="Hz"><BaseUnit s="-1"/></Unit>
  <Unit name="J"><BaseUnit kg="1" m="2" s="-2"/></Unit>
  <Unit name="s"><BaseUnit s="1"/><DisplayUnit name="ms" factor="1000"/></Unit>
  <Unit name="1/m"><BaseUnit m="-1"/></Unit>
  <Unit name="1"><BaseUnit/></Unit>
  <Unit name="m/km"><BaseUnit factor="0.001"/></Unit>
</UnitDefinitions>
