<?xml version="1.0" encoding="UTF-8"?>
<!-- Source of truth for the QuarterCar1DOF FMU's variables (see build.rs). -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="QuarterCar1DOF"
  guid="@GUID@"
  description="Quarter-car with a single degree of freedom: sprung mass on the suspension spring and damper, rigid tire, Eq. 26.7. Defaults: Example 26.1."
  author="ride-comfort FMU project"
  version="0.1.0"
  license="MIT OR Apache-2.0"
  variableNamingConvention="structured">
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="road.h" valueReference="0" causality="input" variability="continuous" description="h: vertical displacement of the supporting point, the road height (Eq. 26.7). Linear over a step with slope road.h_dot, or the derivative set by fmi2SetRealInputDerivatives">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="road.h_dot" valueReference="1" causality="input" variability="continuous" description="dh/dt: road vertical velocity, the slope of road.h over the next step (ignored when an input derivative of road.h was set)">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="sprung_mass" valueReference="10" causality="parameter" variability="fixed" description="m: sprung mass of the quarter car (Eq. 26.7)">
      <Real unit="kg" min="1e-3" max="1e5" start="250"/>
    </ScalarVariable>
    <ScalarVariable name="spring_stiffness" valueReference="12" causality="parameter" variability="fixed" description="K: suspension spring stiffness (Eq. 26.7)">
      <Real unit="N/m" displayUnit="kN/m" min="0" max="1e9" start="25000"/>
    </ScalarVariable>
    <ScalarVariable name="damping_coefficient" valueReference="13" causality="parameter" variability="fixed" description="c: shock-absorber damping coefficient (Eq. 26.7)">
      <Real unit="N.s/m" min="0" max="1e7" start="2150"/>
    </ScalarVariable>
    <ScalarVariable name="body.z" valueReference="20" causality="output" variability="continuous" initial="exact" description="z: sprung-mass displacement from static equilibrium, inertial frame (Eq. 26.7); state, start value = initial condition">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="body.v" valueReference="21" causality="output" variability="continuous" initial="exact" description="dz/dt: sprung-mass vertical velocity; state, start value = initial condition">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="body.a" valueReference="22" causality="output" variability="continuous" initial="calculated" description="d2z/dt2: sprung-mass vertical acceleration, the comfort output (Eq. 26.7)">
      <Real unit="m/s2" displayUnit="g"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.deflection" valueReference="26" causality="output" variability="continuous" initial="calculated" description="h - z: suspension deflection, positive in jounce (compression)">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.deflection_rate" valueReference="27" causality="output" variability="continuous" initial="calculated" description="dh/dt - dz/dt: suspension deflection rate, positive in jounce">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.spring_force" valueReference="28" causality="output" variability="continuous" initial="calculated" description="K (h - z): dynamic spring force, positive in compression (Eq. 26.7)">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.damper_force" valueReference="29" causality="output" variability="continuous" initial="calculated" description="c (dh/dt - dz/dt): damper force, positive in compression (Eq. 26.7)">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="tire.force" valueReference="31" causality="output" variability="continuous" initial="calculated" description="Dynamic component of the vertical load on the road, positive in compression: c (dh/dt - dz/dt) + K (h - z) = m d2z/dt2, i.e. -F_z of Eq. 26.13">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.enabled" valueReference="50" causality="parameter" variability="fixed" description="Compute the comfort statistics (comfort.*, tire.force_rms, suspension.travel_*; issue 10) exactly over each step, with the ISO 2631-1 W_k filter appended to the state. Off: the bare exact step, those outputs 0">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.body.a_w" valueReference="60" causality="output" variability="continuous" initial="calculated" description="a_w: body.a weighted with ISO 2631-1 W_k (Annex A), the filter state integrated with the body; 0 while comfort.enabled is false">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.body.a_w_rms" valueReference="61" causality="output" variability="continuous" initial="calculated" description="r.m.s. of comfort.body.a_w since the start (ISO 2631-1 6.1), exact over each step; 0 while comfort.enabled is false">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.body.mtvv" valueReference="62" causality="output" variability="continuous" initial="calculated" description="MTVV: maximum of the running r.m.s. of comfort.body.a_w, exponential form with 1 s integration time (ISO 2631-1 6.3.1); 0 while comfort.enabled is false">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.body.vdv" valueReference="63" causality="output" variability="continuous" initial="calculated" description="VDV = (integral of a_w^4 dt)^(1/4) since the start (ISO 2631-1 6.3.2); 0 while comfort.enabled is false">
      <Real unit="m/s1.75"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.body.a_rms" valueReference="64" causality="output" variability="continuous" initial="calculated" description="r.m.s. of the unweighted body.a since the start; 0 while comfort.enabled is false">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="tire.force_rms" valueReference="65" causality="output" variability="continuous" initial="calculated" description="r.m.s. of the dynamic tire load tire.force since the start (Eqs. 26.25-26.33); 0 while comfort.enabled is false">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.travel_accumulated" valueReference="66" causality="output" variability="continuous" initial="calculated" description="Accumulated suspension travel, integral of |dz/dt - dh/dt (body against road, rigid tire)| dt since the start (Eq. 26.34, errata), exact over each step; 0 while comfort.enabled is false">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.travel_max_jounce" valueReference="67" causality="output" variability="continuous" initial="calculated" description="Largest suspension.deflection in jounce since the start, max(0, max deflection); 0 while comfort.enabled is false">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.travel_max_rebound" valueReference="68" causality="output" variability="continuous" initial="calculated" description="Largest suspension travel in rebound since the start, max(0, -min suspension.deflection); 0 while comfort.enabled is false">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="natural_frequency_1" valueReference="40" causality="calculatedParameter" variability="fixed" initial="calculated" description="f = sqrt(K/m) / (2 pi): undamped natural frequency (Example 26.1)">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="damping_ratio" valueReference="42" causality="calculatedParameter" variability="fixed" initial="calculated" description="zeta = c / c_cr, c_cr = 2 sqrt(K m) (Eq. 26.14)">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="optimum_damping" valueReference="43" causality="calculatedParameter" variability="fixed" initial="calculated" description="c_opt = sqrt(K m / 2) (Eq. 26.12)">
      <Real unit="N.s/m"/>
    </ScalarVariable>
    <ScalarVariable name="damping_to_optimum_ratio" valueReference="44" causality="calculatedParameter" variability="fixed" initial="calculated" description="c / c_opt (Eq. 26.12)">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- @fragment road_source.xml -->
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown name="body.z" dependencies=""/>
      <Unknown name="body.v" dependencies="road.h"/>
      <Unknown name="body.a" dependencies="road.h road.h_dot"/>
      <Unknown name="suspension.deflection" dependencies="road.h"/>
      <Unknown name="suspension.deflection_rate" dependencies="road.h road.h_dot"/>
      <Unknown name="suspension.spring_force" dependencies="road.h"/>
      <Unknown name="suspension.damper_force" dependencies="road.h road.h_dot"/>
      <Unknown name="tire.force" dependencies="road.h road.h_dot"/>
      <Unknown name="comfort.body.a_w" dependencies=""/>
      <Unknown name="comfort.body.a_w_rms" dependencies=""/>
      <Unknown name="comfort.body.mtvv" dependencies=""/>
      <Unknown name="comfort.body.vdv" dependencies=""/>
      <Unknown name="comfort.body.a_rms" dependencies=""/>
      <Unknown name="tire.force_rms" dependencies=""/>
      <Unknown name="suspension.travel_accumulated" dependencies=""/>
      <Unknown name="suspension.travel_max_jounce" dependencies=""/>
      <Unknown name="suspension.travel_max_rebound" dependencies=""/>
    </Outputs>
  </ModelStructure>
</fmiModelDescription>
