<?xml version="1.0" encoding="UTF-8"?>
<!-- Source of truth for the QuarterCarTire FMU's variables. build.rs turns it into the packaged
     modelDescription.xml (adding GUID, CoSimulation, units, log categories, ModelStructure indices)
     and into the Rust table src/fmus uses. ModelStructure here names variables instead of indices. -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="QuarterCarTire"
  guid="@GUID@"
  description="Quarter-car with the tire modelled as a chain of rigid rings (springs k_0, dampers c_0) reduced by component mode synthesis (Eqs. 26.39-26.42, Example 26.5, Fig. 26.23): coordinates z_s, z_u and tire.mode_count constrained-mode amplitudes eta. Defaults: Example 26.5 (3 tire DOFs, 1 mode kept) with m_u = 22 kg, the 25 kg wheel minus the 3 kg of rings, with which the printed frequencies 1.42, 11.61, 88.13 Hz were computed (docs/chapter-notes.md)."
  author="ride-comfort FMU project"
  version="0.1.0"
  license="MIT OR Apache-2.0"
  variableNamingConvention="structured">
  <DefaultExperiment startTime="0" stopTime="2" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="road.h" valueReference="0" causality="input" variability="continuous" description="h: road height at the contact point (Example 26.5: f = h (i w c_0 + k_0) on the last ring). Linear over a step with slope road.h_dot, or the derivative set by fmi2SetRealInputDerivatives">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="road.h_dot" valueReference="1" causality="input" variability="continuous" description="dh/dt: road vertical velocity at the contact point, the slope of road.h over the next step (ignored when an input derivative of road.h was set)">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="sprung_mass" valueReference="10" causality="parameter" variability="fixed" description="m_s: sprung mass (Example 26.5)">
      <Real unit="kg" min="1e-3" max="1e5" start="250"/>
    </ScalarVariable>
    <ScalarVariable name="unsprung_mass" valueReference="11" causality="parameter" variability="fixed" description="m_u: unsprung mass without the tire rings (Example 26.5). Default 22 kg = 25 kg minus the 3 kg of rings, the value behind the printed frequencies (docs/chapter-notes.md)">
      <Real unit="kg" min="1e-3" max="1e5" start="22"/>
    </ScalarVariable>
    <ScalarVariable name="spring_stiffness" valueReference="12" causality="parameter" variability="fixed" description="K: suspension spring stiffness (Example 26.5)">
      <Real unit="N/m" displayUnit="kN/m" min="0" max="1e9" start="25000"/>
    </ScalarVariable>
    <ScalarVariable name="damping_coefficient" valueReference="13" causality="parameter" variability="fixed" description="c: shock-absorber damping coefficient (Example 26.5)">
      <Real unit="N.s/m" min="0" max="1e7" start="2150"/>
    </ScalarVariable>
    <ScalarVariable name="tire.ring_count" valueReference="14" causality="parameter" variability="fixed" description="n: tire degrees of freedom, rim ring (DOF 0 = z_u, the boundary coordinate q_1 of Eq. 26.39) included; n springs in series give the tire stiffness k_0/n. Example 26.5: 3 (its 3x3 M, K, C)">
      <Integer min="1" max="50" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="tire.mode_count" valueReference="15" causality="parameter" variability="fixed" description="k: constrained tire modes kept in Eq. 26.42 (0..n-1; Remark 26.8: k = n-1 is exact). Example 26.5: 1">
      <Integer min="0" max="49" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="tire.ring_mass" valueReference="16" causality="parameter" variability="fixed" description="m_0: mass of each tire ring (Example 26.5: M = m_0 I)">
      <Real unit="kg" min="1e-3" max="1e5" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="tire.ring_stiffness" valueReference="17" causality="parameter" variability="fixed" description="k_0: stiffness of each tire spring, ring to ring and last ring to road (Example 26.5)">
      <Real unit="N/m" displayUnit="kN/m" min="0" max="1e9" start="300000"/>
    </ScalarVariable>
    <ScalarVariable name="tire.ring_damping" valueReference="18" causality="parameter" variability="fixed" description="c_0: damping of each tire damper, parallel to the springs (Example 26.5)">
      <Real unit="N.s/m" min="0" max="1e7" start="100"/>
    </ScalarVariable>
    <ScalarVariable name="gravity" valueReference="300" causality="parameter" variability="fixed" description="g: gravitational acceleration, for the static tire load (m_s + m_u) g">
      <Real unit="m/s2" min="0" max="100" start="9.81"/>
    </ScalarVariable>
    <ScalarVariable name="body.z" valueReference="20" causality="output" variability="continuous" initial="exact" description="z_s: sprung-mass displacement from static equilibrium, inertial frame (Eq. 26.42, Example 26.5); state, start value = initial condition">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="body.v" valueReference="21" causality="output" variability="continuous" initial="exact" description="dz_s/dt: sprung-mass vertical velocity; state, start value = initial condition">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="body.a" valueReference="22" causality="output" variability="continuous" initial="calculated" description="d2z_s/dt2: sprung-mass vertical acceleration (the comfort output, Eq. 26.42 assembled, Eq. 26.32)">
      <Real unit="m/s2" displayUnit="g"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.z" valueReference="23" causality="output" variability="continuous" initial="exact" description="z_u: unsprung-mass (rim ring) displacement from static equilibrium, inertial frame (Eq. 26.42, Example 26.5); state, start value = initial condition">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.v" valueReference="24" causality="output" variability="continuous" initial="exact" description="dz_u/dt: unsprung-mass (rim ring) vertical velocity; state, start value = initial condition">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.a" valueReference="25" causality="output" variability="continuous" initial="calculated" description="d2z_u/dt2: unsprung-mass vertical acceleration (Eq. 26.42, Example 26.5)">
      <Real unit="m/s2" displayUnit="g"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.deflection" valueReference="26" causality="output" variability="continuous" initial="calculated" description="z_u - z_s: suspension (body - wheel) deflection, positive in compression">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.deflection_rate" valueReference="27" causality="output" variability="continuous" initial="calculated" description="d(z_u - z_s)/dt: suspension (body - wheel) deflection rate, positive in compression">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.spring_force" valueReference="28" causality="output" variability="continuous" initial="calculated" description="K*(z_u - z_s): suspension (body - wheel) spring force, positive in compression">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.damper_force" valueReference="29" causality="output" variability="continuous" initial="calculated" description="c*d(z_u - z_s)/dt: suspension (body - wheel) damper force, positive in compression">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="tire.contact_z" valueReference="30" causality="output" variability="continuous" initial="calculated" description="q_last = Psi_last [z_u, eta] + r h: displacement of the ring touching the road (Eq. 26.41 with the kept modes, plus the static correction r h of the dropped modes, r = sum k_0 phi_j,last^2/kappa_j; r = 0 when all modes are kept)">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="tire.deflection" valueReference="31" causality="output" variability="continuous" initial="calculated" description="h - z_u: deflection of the whole tire (rim to road), positive in compression">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="tire.force" valueReference="32" causality="output" variability="continuous" initial="calculated" description="k_0*(h - q_last) + c_0*(dh/dt - dq_last/dt): dynamic force of the road on the last ring, positive in compression (Example 26.5's f)">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="natural_frequency_1" valueReference="40" causality="calculatedParameter" variability="fixed" initial="calculated" description="f_1: first undamped natural frequency of the assembled reduced model (Example 26.5: 1.42 Hz with m_u = 22 kg)">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="natural_frequency_2" valueReference="41" causality="calculatedParameter" variability="fixed" initial="calculated" description="f_2: second undamped natural frequency of the assembled reduced model (Example 26.5: 11.61 Hz)">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="natural_frequency_3" valueReference="42" causality="calculatedParameter" variability="fixed" initial="calculated" description="f_3: third undamped natural frequency of the assembled reduced model (Example 26.5: 88.13 Hz); 0 when tire.mode_count = 0">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="tire.internal_frequency_1" valueReference="43" causality="calculatedParameter" variability="fixed" initial="calculated" description="first natural frequency of the tire with the rim locked, det(K22 - w^2 M22) = 0 (Example 26.5: 547.7 rad/s = 87 Hz, errata: not 457); 0 if n &lt; 2">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="tire.internal_frequency_2" valueReference="44" causality="calculatedParameter" variability="fixed" initial="calculated" description="second natural frequency of the tire with the rim locked (Example 26.5: 949 rad/s = 151 Hz); 0 if n &lt; 3">
      <Real unit="Hz"/>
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
    <ScalarVariable name="tire.force_rms_ratio" valueReference="304" causality="output" variability="continuous" initial="calculated" description="tire.force_rms over the static tire load (sprung_mass + unsprung_mass + tire.ring_count tire.ring_mass) gravity (the road-holding figure of Eqs. 26.30-26.33); 0 while comfort.enabled is false">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="tire.load_min" valueReference="305" causality="output" variability="continuous" initial="calculated" description="Smallest total tire load since the start: the static load (sprung_mass + unsprung_mass + tire.ring_count tire.ring_mass) gravity plus the smallest tire.force (positive in compression); negative: the linear tire would pull (lift-off); 0 while comfort.enabled is false">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tire.lift_off_margin" valueReference="306" causality="output" variability="continuous" initial="calculated" description="tire.load_min over the static load (sprung_mass + unsprung_mass + tire.ring_count tire.ring_mass) gravity: 1 no dynamic load, 0 lift-off; 0 while comfort.enabled is false">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- @fragment road_source.xml -->
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown name="body.z" dependencies=""/>
      <Unknown name="body.v" dependencies=""/>
      <Unknown name="body.a" dependencies="road.h"/>
      <Unknown name="wheel.z" dependencies=""/>
      <Unknown name="wheel.v" dependencies="road.h"/>
      <Unknown name="wheel.a" dependencies="road.h road.h_dot"/>
      <Unknown name="suspension.deflection" dependencies=""/>
      <Unknown name="suspension.deflection_rate" dependencies="road.h"/>
      <Unknown name="suspension.spring_force" dependencies=""/>
      <Unknown name="suspension.damper_force" dependencies="road.h"/>
      <Unknown name="tire.contact_z" dependencies="road.h"/>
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
