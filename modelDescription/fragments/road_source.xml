<?xml version="1.0" encoding="UTF-8"?>
<!-- The built-in road source of every vehicle FMU (src/fmus/road_source.rs), declared once:
     build.rs splices the ScalarVariables below into each vehicle XML at the line
     <!-\- @fragment road_source.xml -\->, and generates crate::generated::fragments::vr.
     Value references 400-449. The choices are RoadProfile's (modelDescription/RoadProfile.xml). -->
<Fragment>
  <ModelVariables>
    <ScalarVariable name="road.source" valueReference="400" causality="parameter" variability="fixed" description="Built-in road: 0 off (the road inputs drive the model, as without it), 1 ISO 8608 random road (Eq. 26.1), 2 half-sine bump (Eq. 26.19), 3 ramp to a transverse slope (Example 26.11), 4 harmonic, 5 measured CSV file; when not 0 the road inputs set by the master are ignored and the model drives over this profile at road.speed">
      <Integer min="0" max="5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="road.speed" valueReference="401" causality="parameter" variability="fixed" description="V: constant vehicle speed over the built-in road (the road is defined in distance; dh/dt = V dh/dx)">
      <Real unit="m/s" displayUnit="km/h" min="0" max="150" start="20"/>
    </ScalarVariable>
    <ScalarVariable name="road.start_distance" valueReference="402" causality="parameter" variability="fixed" description="Distance of the first axle along the built-in road at the start time">
      <Real unit="m" min="-1e6" max="1e7" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="road.random.class" valueReference="403" causality="parameter" variability="fixed" description="ISO 8608 road class (Table 26.1): 0 A, 1 B, 2 C, 3 D, 4 E, 5 F, 6 G, 7 H; used unless road.random.explicit">
      <Integer min="0" max="7" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="road.random.class_level" valueReference="404" causality="parameter" variability="fixed" description="Which c of the class (Table 26.1): 0 lower bound, 1 geometric mean, 2 upper bound">
      <Integer min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="road.random.explicit" valueReference="405" causality="parameter" variability="fixed" description="Use road.random.c and road.random.n (Eq. 26.1) instead of the class">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="road.random.c" valueReference="406" causality="parameter" variability="fixed" description="c of Eq. 26.1, S = c n^-w with n in cycles/m: unit m^(3-w) (m3 for w = 2)">
      <Real unit="1" min="0" max="1" start="2.56e-6"/>
    </ScalarVariable>
    <ScalarVariable name="road.random.n" valueReference="407" causality="parameter" variability="fixed" description="w: exponent of Eq. 26.1 (2 for ISO 8608), below road.random.break_frequency">
      <Real unit="1" min="0" max="5" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="road.random.two_slope" valueReference="408" causality="parameter" variability="fixed" description="Two slopes (the old ISO proposal, Eq. 26.2): exponent road.random.high_n above road.random.break_frequency">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="road.random.break_frequency" valueReference="409" causality="parameter" variability="fixed" description="Spatial frequency where the two-slope spectrum changes slope (1/6 cycles/m: 6 m wavelength)">
      <Real unit="1/m" min="0" max="100" start="0.16666666666666666"/>
    </ScalarVariable>
    <ScalarVariable name="road.random.high_n" valueReference="410" causality="parameter" variability="fixed" description="Exponent above the break frequency (1.37 in the old ISO proposal)">
      <Real unit="1" min="0" max="5" start="1.37"/>
    </ScalarVariable>
    <ScalarVariable name="road.random.band_low" valueReference="411" causality="parameter" variability="fixed" description="Lowest spatial frequency of the random road [cycles/m] (0.01: 100 m wavelength)">
      <Real unit="1/m" min="0" max="100" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="road.random.band_high" valueReference="412" causality="parameter" variability="fixed" description="Highest spatial frequency of the random road [cycles/m] (10: 0.1 m wavelength)">
      <Real unit="1/m" min="0" max="100" start="10"/>
    </ScalarVariable>
    <ScalarVariable name="road.random.seed" valueReference="413" causality="parameter" variability="fixed" description="Seed of the random road: the same seed gives the same road as RoadProfile's random.seed, bit for bit">
      <Integer min="0" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="road.track_width" valueReference="414" causality="parameter" variability="fixed" description="Distance between the two wheel tracks of the built-in road (their coherence; alpha = (h_left - h_right)/track_width for a roll model without a track of its own); a quarter car drives the left track, a half car the centreline (h_left + h_right)/2">
      <Real unit="m" min="0" max="5" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="road.bump.height" valueReference="415" causality="parameter" variability="fixed" description="h_0: height of the half-sine bump (Eq. 26.19; Example 26.2: 0.1 m)">
      <Real unit="m" displayUnit="mm" min="-1" max="1" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="road.bump.length" valueReference="416" causality="parameter" variability="fixed" description="x_2 - x_1: length of the bump (Example 26.2: 0.3 m)">
      <Real unit="m" min="0" max="1000" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="road.bump.position" valueReference="417" causality="parameter" variability="fixed" description="x_1: where the bump starts along the road">
      <Real unit="m" min="-1e6" max="1e7" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="road.ramp.slope" valueReference="418" causality="parameter" variability="fixed" description="alpha_t: transverse slope at the end of the ramp (Example 26.11: 5 deg)">
      <Real unit="rad" displayUnit="deg" min="-0.5" max="0.5" start="0.08726646259971647"/>
    </ScalarVariable>
    <ScalarVariable name="road.ramp.length" valueReference="419" causality="parameter" variability="fixed" description="l_r: length of the ramp (Example 26.11: 10 m), Eq. 26.125">
      <Real unit="m" min="0" max="1e4" start="10"/>
    </ScalarVariable>
    <ScalarVariable name="road.ramp.position" valueReference="420" causality="parameter" variability="fixed" description="Where the ramp starts along the road">
      <Real unit="m" min="-1e6" max="1e7" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="road.harmonic.amplitude" valueReference="421" causality="parameter" variability="fixed" description="Amplitude of the harmonic profile h = A sin(2 pi x / lambda), both tracks">
      <Real unit="m" min="-1" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="road.harmonic.wavelength" valueReference="422" causality="parameter" variability="fixed" description="lambda: wavelength of the harmonic profile">
      <Real unit="m" min="0" max="1e4" start="5"/>
    </ScalarVariable>
    <ScalarVariable name="road.measured.file" valueReference="423" causality="parameter" variability="fixed" description="CSV file of distance [m], height [m] (one column: both tracks) or left and right heights: an absolute path, or a name in the FMU's resources/ folder">
      <String start=""/>
    </ScalarVariable>
  </ModelVariables>
</Fragment>
