<?xml version="1.0" encoding="UTF-8"?>
<!-- For the vehicle FMUs without axle distances of their own (the roll models): where the rear
     axle is on the built-in road. Spliced by build.rs at <!-\- @fragment road_wheelbase.xml -\->. -->
<Fragment>
  <ModelVariables>
    <ScalarVariable name="road.wheelbase" valueReference="430" causality="parameter" variability="fixed" description="l: distance of the rear axle behind the front on the built-in road (Eq. 26.95: the rear axle sees the front's road l later in distance)">
      <Real unit="m" min="0" max="20" start="2.66"/>
    </ScalarVariable>
  </ModelVariables>
</Fragment>
