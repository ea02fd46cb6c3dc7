<?xml version="1.0" encoding="UTF-8"?>
<!-- Source of truth for the QuarterCarAbsorber FMU's variables. build.rs turns it into the packaged
     modelDescription.xml (adding GUID, CoSimulation, units, log categories, ModelStructure indices)
     and into the Rust table src/fmus uses. ModelStructure here names variables instead of indices. -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="QuarterCarAbsorber"
  guid="@GUID@"
  description="Quarter-car with a dynamic vibration absorber (mass m_d on spring k_d and damper c_d) on the unsprung mass, Eq. 26.38, Fig. 26.21b. Defaults: Example 26.3's car with the absorber of Fig. 26.22, line 2: m_d = 0.05 m_s = 12.5 kg, sqrt(k_d/m_d) = 0.89 sqrt(K/m_s) (k_d = 990.125 N/m), c_d = 2 sqrt(k_d m_d) = 222.5 N s/m. Den Hartog's optimum (Eqs. 26.36, 26.37) is a calculated parameter."
  author="ride-comfort FMU project"
  version="0.1.0"
  license="MIT OR Apache-2.0"
  variableNamingConvention="structured">
  <DefaultExperiment startTime="0" stopTime="2" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="road.h" valueReference="0" causality="input" variability="continuous" description="h: road height at the contact point (Eq. 26.38). Linear over a step with slope road.h_dot, or the derivative set by fmi2SetRealInputDerivatives">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="road.h_dot" valueReference="1" causality="input" variability="continuous" description="dh/dt: road vertical velocity at the contact point, the slope of road.h over the next step (ignored when an input derivative of road.h was set)">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="sprung_mass" valueReference="10" causality="parameter" variability="fixed" description="m_s: sprung mass (Eq. 26.38); Example 26.3">
      <Real unit="kg" min="1e-3" max="1e5" start="250"/>
    </ScalarVariable>
    <ScalarVariable name="absorber_mass" valueReference="11" causality="parameter" variability="fixed" description="m_d: absorber mass (Eq. 26.38). Default 0.05 m_s = 12.5 kg (Fig. 26.22, line 2)">
      <Real unit="kg" min="1e-3" max="1e5" start="12.5"/>
    </ScalarVariable>
    <ScalarVariable name="unsprung_mass" valueReference="12" causality="parameter" variability="fixed" description="m_u: unsprung mass (Eq. 26.38); Example 26.3">
      <Real unit="kg" min="1e-3" max="1e5" start="25"/>
    </ScalarVariable>
    <ScalarVariable name="spring_stiffness" valueReference="13" causality="parameter" variability="fixed" description="K: suspension spring stiffness, body - wheel (Eq. 26.38); Example 26.3">
      <Real unit="N/m" displayUnit="kN/m" min="0" max="1e9" start="25000"/>
    </ScalarVariable>
    <ScalarVariable name="damping_coefficient" valueReference="14" causality="parameter" variability="fixed" description="c: shock-absorber damping coefficient, body - wheel (Eq. 26.38); Example 26.3">
      <Real unit="N.s/m" min="0" max="1e7" start="2150"/>
    </ScalarVariable>
    <ScalarVariable name="absorber_stiffness" valueReference="15" causality="parameter" variability="fixed" description="k_d: absorber spring stiffness, absorber mass - wheel (Eq. 26.38). Default from Fig. 26.22 line 2: sqrt(k_d/m_d) = 0.89 sqrt(K/m_s) = 8.9 rad/s, k_d = 12.5 * 8.9^2 = 990.125 N/m">
      <Real unit="N/m" min="0" max="1e9" start="990.125"/>
    </ScalarVariable>
    <ScalarVariable name="absorber_damping" valueReference="16" causality="parameter" variability="fixed" description="c_d: absorber damping coefficient, absorber mass - wheel (Eq. 26.38). Default from Fig. 26.22 line 2: c_d = 2 sqrt(k_d m_d) = 2 sqrt(990.125 * 12.5) = 222.5 N s/m">
      <Real unit="N.s/m" min="0" max="1e7" start="222.5"/>
    </ScalarVariable>
    <ScalarVariable name="tire_stiffness" valueReference="17" causality="parameter" variability="fixed" description="P (k_t): radial tire stiffness (Eq. 26.38); Example 26.3">
      <Real unit="N/m" displayUnit="kN/m" min="0" max="1e9" start="100000"/>
    </ScalarVariable>
    <ScalarVariable name="tire_damping" valueReference="18" causality="parameter" variability="fixed" description="c_p: tire damping (Eq. 26.38)">
      <Real unit="N.s/m" min="0" max="1e7" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="gravity" valueReference="300" causality="parameter" variability="fixed" description="g: gravitational acceleration, for the static tire load (m_s + m_u) g">
      <Real unit="m/s2" min="0" max="100" start="9.81"/>
    </ScalarVariable>
    <ScalarVariable name="body.z" valueReference="20" causality="output" variability="continuous" initial="exact" description="z_s: sprung-mass displacement from static equilibrium, inertial frame (Eq. 26.38); state, start value = initial condition">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="body.v" valueReference="21" causality="output" variability="continuous" initial="exact" description="dz_s/dt: sprung-mass vertical velocity; state, start value = initial condition">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="body.a" valueReference="22" causality="output" variability="continuous" initial="calculated" description="d2z_s/dt2: sprung-mass vertical acceleration (the comfort output, Eqs. 26.38, 26.32)">
      <Real unit="m/s2" displayUnit="g"/>
    </ScalarVariable>
    <ScalarVariable name="absorber.z" valueReference="23" causality="output" variability="continuous" initial="exact" description="z_d: absorber-mass displacement from static equilibrium, inertial frame (Eq. 26.38); state, start value = initial condition">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="absorber.v" valueReference="24" causality="output" variability="continuous" initial="exact" description="dz_d/dt: absorber-mass vertical velocity; state, start value = initial condition">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="absorber.a" valueReference="25" causality="output" variability="continuous" initial="calculated" description="d2z_d/dt2: absorber-mass vertical acceleration (Eq. 26.38)">
      <Real unit="m/s2" displayUnit="g"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.z" valueReference="26" causality="output" variability="continuous" initial="exact" description="z_u: unsprung-mass displacement from static equilibrium, inertial frame (Eq. 26.38); state, start value = initial condition">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.v" valueReference="27" causality="output" variability="continuous" initial="exact" description="dz_u/dt: unsprung-mass vertical velocity; state, start value = initial condition">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.a" valueReference="28" causality="output" variability="continuous" initial="calculated" description="d2z_u/dt2: unsprung-mass vertical acceleration (Eq. 26.38)">
      <Real unit="m/s2" displayUnit="g"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.deflection" valueReference="29" causality="output" variability="continuous" initial="calculated" description="z_u - z_s: suspension (body - wheel) deflection, positive in compression">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.deflection_rate" valueReference="30" causality="output" variability="continuous" initial="calculated" description="d(z_u - z_s)/dt: suspension (body - wheel) deflection rate, positive in compression">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.spring_force" valueReference="31" causality="output" variability="continuous" initial="calculated" description="K*(z_u - z_s): suspension (body - wheel) spring force, positive in compression">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.damper_force" valueReference="32" causality="output" variability="continuous" initial="calculated" description="c*d(z_u - z_s)/dt: suspension (body - wheel) damper force, positive in compression">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="absorber.deflection" valueReference="33" causality="output" variability="continuous" initial="calculated" description="z_u - z_d: absorber spring deflection, positive in compression">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="absorber.force" valueReference="34" causality="output" variability="continuous" initial="calculated" description="k_d*(z_u - z_d) + c_d*d(z_u - z_d)/dt: force of the absorber on its mass, positive upward (Eq. 26.38)">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="tire.deflection" valueReference="35" causality="output" variability="continuous" initial="calculated" description="h - z_u: dynamic tire deflection, positive in compression">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="tire.force" valueReference="36" causality="output" variability="continuous" initial="calculated" description="F_z = P*(h - z_u) + c_p*(dh/dt - dz_u/dt): dynamic component of the vertical tire load, positive in compression (Eqs. 26.25, 26.38)">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="natural_frequency_1" valueReference="40" causality="calculatedParameter" variability="fixed" initial="calculated" description="f_1: first undamped natural frequency, det(K - w^2 M) = 0 with the matrices of Eq. 26.38">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="natural_frequency_2" valueReference="41" causality="calculatedParameter" variability="fixed" initial="calculated" description="f_2: second undamped natural frequency (Eq. 26.38)">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="natural_frequency_3" valueReference="42" causality="calculatedParameter" variability="fixed" initial="calculated" description="f_3: third undamped natural frequency (Eq. 26.38)">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="absorber_tuning_frequency" valueReference="43" causality="calculatedParameter" variability="fixed" initial="calculated" description="sqrt(k_d/m_d)/(2 pi): natural frequency of the absorber on a fixed wheel (Fig. 26.22)">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="absorber_optimum_stiffness" valueReference="44" causality="calculatedParameter" variability="fixed" initial="calculated" description="(k_d)_opt = k m m_d/(m + m_d)^2 (Den Hartog, Eq. 26.36) for the wheel-hop system the absorber sits on: m = m_u held by k = K + P (sprung mass at rest)">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="absorber_optimum_damping" valueReference="45" causality="calculatedParameter" variability="fixed" initial="calculated" description="(c_d)_opt = m_d/(m + m_d) sqrt(3 k m m_d/(2 (m + m_d))) (Den Hartog, Eq. 26.37) with m = m_u, k = K + P as for absorber_optimum_stiffness">
      <Real unit="N.s/m"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.enabled" valueReference="310" causality="parameter" variability="fixed" description="Compute the comfort statistics (comfort.*, tire.force_rms*, tire.load_min, tire.lift_off_margin, suspension.travel_*; issue 10) exactly over each step, with the ISO 2631-1 filters appended to the state. Off: the bare step, those outputs 0">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.body.a_w" valueReference="311" causality="output" variability="continuous" initial="calculated" description="a_w: body.a weighted with ISO 2631-1 W_k (Annex A), the filter state integrated with the model; 0 while comfort.enabled is false">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.body.a_w_rms" valueReference="312" causality="output" variability="continuous" initial="calculated" description="r.m.s. of comfort.body.a_w since the start (ISO 2631-1 6.1), exact over each step; 0 while comfort.enabled is false">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.body.mtvv" valueReference="313" causality="output" variability="continuous" initial="calculated" description="MTVV: maximum of the running r.m.s. of comfort.body.a_w, exponential form with 1 s integration time (ISO 2631-1 6.3.1); 0 while comfort.enabled is false">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.body.running_rms" valueReference="360" causality="output" variability="continuous" initial="calculated" description="Running r.m.s. of comfort.body.a_w now: sqrt((1/tau) integral of a_w^2(u) exp((u - t)/tau) du), the exponential form with tau = 1 s integration time (ISO 2631-1 6.3.1), exact over each step; its maximum over the run is comfort.body.mtvv; 0 while comfort.enabled is false">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.body.vdv" valueReference="314" causality="output" variability="continuous" initial="calculated" description="VDV = (integral of a_w^4 dt)^(1/4) of comfort.body.a_w since the start (ISO 2631-1 6.3.2); 0 while comfort.enabled is false">
      <Real unit="m/s1.75"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.body.a_rms" valueReference="315" causality="output" variability="continuous" initial="calculated" description="r.m.s. of the unweighted body.a since the start; 0 while comfort.enabled is false">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="tire.force_rms" valueReference="316" causality="output" variability="continuous" initial="calculated" description="r.m.s. of the dynamic tire load tire.force since the start (Eqs. 26.25-26.33); 0 while comfort.enabled is false">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.travel_accumulated" valueReference="317" causality="output" variability="continuous" initial="calculated" description="Accumulated suspension travel, integral of |suspension.deflection_rate| dt since the start (Eq. 26.34, errata), exact over each step; 0 while comfort.enabled is false">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.travel_max_jounce" valueReference="318" causality="output" variability="continuous" initial="calculated" description="Largest suspension.deflection in jounce since the start, max(0, max deflection); 0 while comfort.enabled is false">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.travel_max_rebound" valueReference="319" causality="output" variability="continuous" initial="calculated" description="Largest suspension travel in rebound since the start, max(0, -min suspension.deflection); 0 while comfort.enabled is false">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.body.crest_factor" valueReference="301" causality="output" variability="continuous" initial="calculated" description="Crest factor: peak |comfort.body.a_w| over comfort.body.a_w_rms since the start (ISO 2631-1 6.2); 0 while comfort.enabled is false">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.body.a_wf" valueReference="302" causality="output" variability="continuous" initial="calculated" description="a_wf: body.a weighted with ISO 2631-1 W_f (motion sickness, Annex A), the filter state integrated with the model; 0 while comfort.enabled is false">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.body.msdv" valueReference="303" causality="output" variability="continuous" initial="calculated" description="MSDV = (integral of a_wf^2 dt)^(1/2) since the start, the motion sickness dose value (ISO 2631-1 9, Annex D); 0 while comfort.enabled is false">
      <Real unit="m/s1.5"/>
    </ScalarVariable>
    <ScalarVariable name="tire.force_rms_ratio" valueReference="304" causality="output" variability="continuous" initial="calculated" description="tire.force_rms over the static tire load (sprung_mass + absorber_mass + unsprung_mass) gravity (the road-holding figure of Eqs. 26.30-26.33); 0 while comfort.enabled is false">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="tire.load_min" valueReference="305" causality="output" variability="continuous" initial="calculated" description="Smallest total tire load since the start: the static load (sprung_mass + absorber_mass + unsprung_mass) gravity plus the smallest tire.force (positive in compression); negative: the linear tire would pull (lift-off); 0 while comfort.enabled is false">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tire.lift_off_margin" valueReference="306" causality="output" variability="continuous" initial="calculated" description="tire.load_min over the static load (sprung_mass + absorber_mass + unsprung_mass) gravity: 1 no dynamic load, 0 lift-off; 0 while comfort.enabled is false">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- @fragment road_source.xml -->
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown name="body.z" dependencies=""/>
      <Unknown name="body.v" dependencies=""/>
      <Unknown name="body.a" dependencies="road.h"/>
      <Unknown name="absorber.z" dependencies=""/>
      <Unknown name="absorber.v" dependencies=""/>
      <Unknown name="absorber.a" dependencies="road.h"/>
      <Unknown name="wheel.z" dependencies=""/>
      <Unknown name="wheel.v" dependencies="road.h"/>
      <Unknown name="wheel.a" dependencies="road.h road.h_dot"/>
      <Unknown name="suspension.deflection" dependencies=""/>
      <Unknown name="suspension.deflection_rate" dependencies="road.h"/>
      <Unknown name="suspension.spring_force" dependencies=""/>
      <Unknown name="suspension.damper_force" dependencies="road.h"/>
      <Unknown name="absorber.deflection" dependencies=""/>
      <Unknown name="absorber.force" dependencies="road.h"/>
      <Unknown name="tire.deflection" dependencies="road.h"/>
      <Unknown name="tire.force" dependencies="road.h road.h_dot"/>
      <Unknown name="comfort.body.a_w" dependencies=""/>
      <Unknown name="comfort.body.a_w_rms" dependencies=""/>
      <Unknown name="comfort.body.mtvv" dependencies=""/>
      <Unknown name="comfort.body.running_rms" dependencies=""/>
      <Unknown name="comfort.body.vdv" dependencies=""/>
      <Unknown name="comfort.body.a_rms" dependencies=""/>
      <Unknown name="tire.force_rms" dependencies=""/>
      <Unknown name="suspension.travel_accumulated" dependencies=""/>
      <Unknown name="suspension.travel_max_jounce" dependencies=""/>
      <Unknown name="suspension.travel_max_rebound" dependencies=""/>
      <Unknown name="comfort.body.crest_factor" dependencies=""/>
      <Unknown name="comfort.body.a_wf" dependencies=""/>
      <Unknown name="comfort.body.msdv" dependencies=""/>
      <Unknown name="tire.force_rms_ratio" dependencies=""/>
      <Unknown name="tire.load_min" dependencies=""/>
      <Unknown name="tire.lift_off_margin" dependencies=""/>
    </Outputs>
  </ModelStructure>
</fmiModelDescription>
