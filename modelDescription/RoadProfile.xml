<?xml version="1.0" encoding="UTF-8"?>
<!-- Source of truth for the RoadProfile FMU's variables (see modelDescription/QuarterCar2DOF.xml). -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="RoadProfile"
  guid="@GUID@"
  description="Road profile source: ISO 8608 random road (Eq. 26.1, Table 26.1) on two correlated tracks, Eq. 26.19 bump, Example 26.11 ramp, harmonic or measured profile, under up to four axles of a vehicle whose speed is an input; heights, rates and transverse slopes named to connect to the vehicle FMUs' road inputs."
  author="ride-comfort FMU project"
  version="0.1.0"
  license="MIT OR Apache-2.0"
  variableNamingConvention="structured">
  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="vehicle.speed" valueReference="0" causality="input" variability="continuous" description="V: vehicle speed along the road, linear over a step (slope from fmi2SetRealInputDerivatives, else held); the start is the constant speed of a master that connects nothing. Must not become negative">
      <Real unit="m/s" displayUnit="km/h" min="0" start="20"/>
    </ScalarVariable>
    <ScalarVariable name="profile.kind" valueReference="10" causality="parameter" variability="fixed" description="Road profile: 0 flat, 1 ISO 8608 random (Eq. 26.1), 2 half-sine bump (Eq. 26.19), 3 ramp to a transverse slope (Example 26.11), 4 harmonic, 5 measured CSV file (an Integer, not an Enumeration: libcosim ignores Enumeration variables)">
      <Integer min="0" max="5" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="random.class" valueReference="11" causality="parameter" variability="fixed" description="ISO 8608 road class (Table 26.1): 0 A, 1 B, 2 C, 3 D, 4 E, 5 F, 6 G, 7 H; used unless random.explicit">
      <Integer min="0" max="7" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="random.class_level" valueReference="12" causality="parameter" variability="fixed" description="Which c of the class (Table 26.1): 0 lower bound, 1 geometric mean, 2 upper bound">
      <Integer min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="random.explicit" valueReference="13" causality="parameter" variability="fixed" description="Use random.c and random.n (Eq. 26.1) instead of the class">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="random.c" valueReference="14" causality="parameter" variability="fixed" description="c of Eq. 26.1, S = c n^-w with n in cycles/m: unit m^(3-w) (m3 for w = 2)">
      <Real unit="1" min="0" start="2.56e-6"/>
    </ScalarVariable>
    <ScalarVariable name="random.n" valueReference="15" causality="parameter" variability="fixed" description="w: exponent of Eq. 26.1 (2 for ISO 8608), below random.break_frequency">
      <Real unit="1" min="0" max="5" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="random.two_slope" valueReference="16" causality="parameter" variability="fixed" description="Two slopes (the old ISO proposal, Eq. 26.2): exponent random.high_n above random.break_frequency">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="random.break_frequency" valueReference="17" causality="parameter" variability="fixed" description="Spatial frequency where the two-slope spectrum changes slope (1/6 cycles/m: 6 m wavelength)">
      <Real unit="1/m" min="0" start="0.16666666666666666"/>
    </ScalarVariable>
    <ScalarVariable name="random.high_n" valueReference="18" causality="parameter" variability="fixed" description="Exponent above the break frequency (1.37 in the old ISO proposal)">
      <Real unit="1" min="0" max="5" start="1.37"/>
    </ScalarVariable>
    <ScalarVariable name="random.band_low" valueReference="19" causality="parameter" variability="fixed" description="Lowest spatial frequency generated [cycles/m] (0.01: 100 m wavelength)">
      <Real unit="1/m" min="0" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="random.band_high" valueReference="20" causality="parameter" variability="fixed" description="Highest spatial frequency generated [cycles/m] (10: 0.1 m wavelength)">
      <Real unit="1/m" min="0" start="10"/>
    </ScalarVariable>
    <ScalarVariable name="random.seed" valueReference="21" causality="parameter" variability="fixed" description="Seed of the random road: the same seed gives the same road, bit for bit, at any communication step">
      <Integer min="0" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="track_width" valueReference="22" causality="parameter" variability="fixed" description="Distance between the left and right wheel tracks (left/right coherence of the random road, transverse slope alpha = (h_left - h_right)/track_width)">
      <Real unit="m" min="0" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="axle_count" valueReference="23" causality="parameter" variability="fixed" description="Number of axles (1..4); outputs of the axles beyond it are 0">
      <Integer min="1" max="4" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wheelbase" valueReference="24" causality="parameter" variability="fixed" description="l: distance of the second (rear) axle behind the first (Eq. 26.95: the rear sees the front's road l later in distance)">
      <Real unit="m" min="0" start="2.66"/>
    </ScalarVariable>
    <ScalarVariable name="axle3.offset" valueReference="25" causality="parameter" variability="fixed" description="Distance of the third axle behind the first">
      <Real unit="m" min="0" start="4"/>
    </ScalarVariable>
    <ScalarVariable name="axle4.offset" valueReference="26" causality="parameter" variability="fixed" description="Distance of the fourth axle behind the first">
      <Real unit="m" min="0" start="5"/>
    </ScalarVariable>
    <ScalarVariable name="start_distance" valueReference="27" causality="parameter" variability="fixed" description="Distance of the first axle along the road at the start time">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="bump.height" valueReference="30" causality="parameter" variability="fixed" description="h_0: height of the half-sine bump (Eq. 26.19; Example 26.2: 0.1 m)">
      <Real unit="m" displayUnit="mm" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="bump.length" valueReference="31" causality="parameter" variability="fixed" description="x_2 - x_1: length of the bump (Example 26.2: 0.3 m)">
      <Real unit="m" min="0" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="bump.position" valueReference="32" causality="parameter" variability="fixed" description="x_1: where the bump starts along the road (3 m: reached at t = 0.1 s at 30 m/s, as in the README example)">
      <Real unit="m" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="ramp.slope" valueReference="33" causality="parameter" variability="fixed" description="alpha_t: transverse slope at the end of the ramp (Example 26.11: 5 deg)">
      <Real unit="rad" displayUnit="deg" start="0.08726646259971647"/>
    </ScalarVariable>
    <ScalarVariable name="ramp.length" valueReference="34" causality="parameter" variability="fixed" description="l_r: length of the ramp (Example 26.11: 10 m), Eq. 26.125">
      <Real unit="m" min="0" start="10"/>
    </ScalarVariable>
    <ScalarVariable name="ramp.position" valueReference="35" causality="parameter" variability="fixed" description="Where the ramp starts along the road (0: the first axle meets it at the start, as in Eq. 26.125)">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="harmonic.amplitude" valueReference="36" causality="parameter" variability="fixed" description="Amplitude of the harmonic profile h = A sin(2 pi x / lambda), both tracks">
      <Real unit="m" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="harmonic.wavelength" valueReference="37" causality="parameter" variability="fixed" description="lambda: wavelength of the harmonic profile">
      <Real unit="m" min="0" start="5"/>
    </ScalarVariable>
    <ScalarVariable name="measured.file" valueReference="38" causality="parameter" variability="fixed" description="CSV file of distance [m], height [m] (one column: both tracks) or left and right heights: a name in the FMU's resources/ folder, or an absolute path">
      <String start="example_profile.csv"/>
    </ScalarVariable>
    <ScalarVariable name="iri.sample_spacing" valueReference="440" causality="parameter" variability="fixed" description="dx: spacing of the profile samples the IRI outputs are computed from (ASTM E1926: at most 0.25 m, the moving average's base)">
      <Real unit="m" min="0.001" max="0.25" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="travelled_distance" valueReference="100" causality="output" variability="continuous" initial="calculated" description="x: distance of the first axle along the road, integrated exactly for a speed linear over each step">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="road.h" valueReference="101" causality="output" variability="continuous" initial="calculated" description="road height under the first axle's left wheel (to connect a quarter car's road.h)">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="road.h_dot" valueReference="102" causality="output" variability="continuous" initial="calculated" description="dh/dt = V dh/dx under the first axle's left wheel (exact, not a difference)">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="road.front.left.h" valueReference="110" causality="output" variability="continuous" initial="calculated" description="road height under the first axle's left wheel">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="road.front.left.h_dot" valueReference="111" causality="output" variability="continuous" initial="calculated" description="dh/dt = V dh/dx under the first axle's left wheel">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="road.front.right.h" valueReference="112" causality="output" variability="continuous" initial="calculated" description="road height under the first axle's right wheel">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="road.front.right.h_dot" valueReference="113" causality="output" variability="continuous" initial="calculated" description="dh/dt = V dh/dx under the first axle's right wheel">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="road.front.h" valueReference="114" causality="output" variability="continuous" initial="calculated" description="road height at the first axle's centre, (h_left + h_right)/2 (to connect a half car's road.front.h)">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="road.front.h_dot" valueReference="115" causality="output" variability="continuous" initial="calculated" description="rate of road.front.h">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="road.front.alpha" valueReference="116" causality="output" variability="continuous" initial="calculated" description="alpha: transverse slope at the first axle, (h_left - h_right)/track_width (to connect a roll model's road.front.alpha)">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="road.front.alpha_dot" valueReference="117" causality="output" variability="continuous" initial="calculated" description="d alpha/dt at the first axle">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="road.rear.left.h" valueReference="130" causality="output" variability="continuous" initial="calculated" description="road height under the second axle's left wheel">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="road.rear.left.h_dot" valueReference="131" causality="output" variability="continuous" initial="calculated" description="dh/dt = V dh/dx under the second axle's left wheel">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="road.rear.right.h" valueReference="132" causality="output" variability="continuous" initial="calculated" description="road height under the second axle's right wheel">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="road.rear.right.h_dot" valueReference="133" causality="output" variability="continuous" initial="calculated" description="dh/dt = V dh/dx under the second axle's right wheel">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="road.rear.h" valueReference="134" causality="output" variability="continuous" initial="calculated" description="road height at the second axle's centre, (h_left + h_right)/2 (to connect a half car's road.rear.h)">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="road.rear.h_dot" valueReference="135" causality="output" variability="continuous" initial="calculated" description="rate of road.rear.h">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="road.rear.alpha" valueReference="136" causality="output" variability="continuous" initial="calculated" description="alpha: transverse slope at the second axle, (h_left - h_right)/track_width (to connect a roll model's road.rear.alpha)">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="road.rear.alpha_dot" valueReference="137" causality="output" variability="continuous" initial="calculated" description="d alpha/dt at the second axle">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="road.axle3.left.h" valueReference="150" causality="output" variability="continuous" initial="calculated" description="road height under the third axle's left wheel">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="road.axle3.left.h_dot" valueReference="151" causality="output" variability="continuous" initial="calculated" description="dh/dt = V dh/dx under the third axle's left wheel">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="road.axle3.right.h" valueReference="152" causality="output" variability="continuous" initial="calculated" description="road height under the third axle's right wheel">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="road.axle3.right.h_dot" valueReference="153" causality="output" variability="continuous" initial="calculated" description="dh/dt = V dh/dx under the third axle's right wheel">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="road.axle3.h" valueReference="154" causality="output" variability="continuous" initial="calculated" description="road height at the third axle's centre, (h_left + h_right)/2 (to connect a half car's road.axle3.h)">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="road.axle3.h_dot" valueReference="155" causality="output" variability="continuous" initial="calculated" description="rate of road.axle3.h">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="road.axle3.alpha" valueReference="156" causality="output" variability="continuous" initial="calculated" description="alpha: transverse slope at the third axle, (h_left - h_right)/track_width (to connect a roll model's road.axle3.alpha)">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="road.axle3.alpha_dot" valueReference="157" causality="output" variability="continuous" initial="calculated" description="d alpha/dt at the third axle">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="road.axle4.left.h" valueReference="170" causality="output" variability="continuous" initial="calculated" description="road height under the fourth axle's left wheel">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="road.axle4.left.h_dot" valueReference="171" causality="output" variability="continuous" initial="calculated" description="dh/dt = V dh/dx under the fourth axle's left wheel">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="road.axle4.right.h" valueReference="172" causality="output" variability="continuous" initial="calculated" description="road height under the fourth axle's right wheel">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="road.axle4.right.h_dot" valueReference="173" causality="output" variability="continuous" initial="calculated" description="dh/dt = V dh/dx under the fourth axle's right wheel">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="road.axle4.h" valueReference="174" causality="output" variability="continuous" initial="calculated" description="road height at the fourth axle's centre, (h_left + h_right)/2 (to connect a half car's road.axle4.h)">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="road.axle4.h_dot" valueReference="175" causality="output" variability="continuous" initial="calculated" description="rate of road.axle4.h">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="road.axle4.alpha" valueReference="176" causality="output" variability="continuous" initial="calculated" description="alpha: transverse slope at the fourth axle, (h_left - h_right)/track_width (to connect a roll model's road.axle4.alpha)">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="road.axle4.alpha_dot" valueReference="177" causality="output" variability="continuous" initial="calculated" description="d alpha/dt at the fourth axle">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="road.front.left.iri" valueReference="441" causality="output" variability="continuous" initial="calculated" description="IRI of the profile produced so far under the first axle's left wheel (from start_distance): the golden car of section 26.4.3 at 80 km/h on the profile in distance, whatever the vehicle speed, as ASTM E1926 (Eq. 26.34, errata); 0 until 11.25 m of profile">
      <Real unit="m/km"/>
    </ScalarVariable>
    <ScalarVariable name="road.front.right.iri" valueReference="442" causality="output" variability="continuous" initial="calculated" description="IRI of the profile produced so far under the first axle's right wheel, as road.front.left.iri">
      <Real unit="m/km"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <!-- dependent: road rates V h'(x), their factor h'(x) changes as the vehicle advances -->
    <Outputs dependenciesKind="dependent">
      <Unknown name="travelled_distance" dependencies=""/>
      <Unknown name="road.h" dependencies=""/>
      <Unknown name="road.h_dot" dependencies="vehicle.speed"/>
      <Unknown name="road.front.left.h" dependencies=""/>
      <Unknown name="road.front.left.h_dot" dependencies="vehicle.speed"/>
      <Unknown name="road.front.right.h" dependencies=""/>
      <Unknown name="road.front.right.h_dot" dependencies="vehicle.speed"/>
      <Unknown name="road.front.h" dependencies=""/>
      <Unknown name="road.front.h_dot" dependencies="vehicle.speed"/>
      <Unknown name="road.front.alpha" dependencies=""/>
      <Unknown name="road.front.alpha_dot" dependencies="vehicle.speed"/>
      <Unknown name="road.rear.left.h" dependencies=""/>
      <Unknown name="road.rear.left.h_dot" dependencies="vehicle.speed"/>
      <Unknown name="road.rear.right.h" dependencies=""/>
      <Unknown name="road.rear.right.h_dot" dependencies="vehicle.speed"/>
      <Unknown name="road.rear.h" dependencies=""/>
      <Unknown name="road.rear.h_dot" dependencies="vehicle.speed"/>
      <Unknown name="road.rear.alpha" dependencies=""/>
      <Unknown name="road.rear.alpha_dot" dependencies="vehicle.speed"/>
      <Unknown name="road.axle3.left.h" dependencies=""/>
      <Unknown name="road.axle3.left.h_dot" dependencies="vehicle.speed"/>
      <Unknown name="road.axle3.right.h" dependencies=""/>
      <Unknown name="road.axle3.right.h_dot" dependencies="vehicle.speed"/>
      <Unknown name="road.axle3.h" dependencies=""/>
      <Unknown name="road.axle3.h_dot" dependencies="vehicle.speed"/>
      <Unknown name="road.axle3.alpha" dependencies=""/>
      <Unknown name="road.axle3.alpha_dot" dependencies="vehicle.speed"/>
      <Unknown name="road.axle4.left.h" dependencies=""/>
      <Unknown name="road.axle4.left.h_dot" dependencies="vehicle.speed"/>
      <Unknown name="road.axle4.right.h" dependencies=""/>
      <Unknown name="road.axle4.right.h_dot" dependencies="vehicle.speed"/>
      <Unknown name="road.axle4.h" dependencies=""/>
      <Unknown name="road.axle4.h_dot" dependencies="vehicle.speed"/>
      <Unknown name="road.axle4.alpha" dependencies=""/>
      <Unknown name="road.axle4.alpha_dot" dependencies="vehicle.speed"/>
      <Unknown name="road.front.left.iri" dependencies=""/>
      <Unknown name="road.front.right.iri" dependencies=""/>
    </Outputs>
  </ModelStructure>
</fmiModelDescription>
