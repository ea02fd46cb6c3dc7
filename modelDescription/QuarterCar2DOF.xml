<?xml version="1.0" encoding="UTF-8"?>
<!-- Source of truth for the QuarterCar2DOF FMU's variables. build.rs turns it into the packaged
     modelDescription.xml (adding GUID, CoSimulation, units, log categories, ModelStructure indices)
     and into the Rust table src/fmus uses. ModelStructure here names variables instead of indices. -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="QuarterCar2DOF"
  guid="@GUID@"
  description="Quarter-car with two degrees of freedom (sprung and unsprung mass, tire spring and damper), Eq. 26.22, with the linearized suspension kinematics of Eqs. 26.54-26.65 (beta, gamma, delta). Defaults: Example 26.3."
  author="ride-comfort FMU project"
  version="0.1.0"
  license="MIT OR Apache-2.0"
  variableNamingConvention="structured">
  <DefaultExperiment startTime="0" stopTime="2" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="road.h" valueReference="0" causality="input" variability="continuous" description="h: road height at the contact point (Eq. 26.22). Linear over a step with slope road.h_dot, or the derivative set by fmi2SetRealInputDerivatives">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="road.h_dot" valueReference="1" causality="input" variability="continuous" description="dh/dt: road vertical velocity at the contact point, the slope of road.h over the next step (ignored when an input derivative of road.h was set)">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="sprung_mass" valueReference="10" causality="parameter" variability="fixed" description="m_s: sprung mass of the quarter car (Eq. 26.22)">
      <Real unit="kg" min="1e-3" max="1e5" start="250"/>
    </ScalarVariable>
    <ScalarVariable name="unsprung_mass" valueReference="11" causality="parameter" variability="fixed" description="m_u: unsprung mass (wheel, hub, brake, part of the links) (Eq. 26.22)">
      <Real unit="kg" min="1e-3" max="1e5" start="25"/>
    </ScalarVariable>
    <ScalarVariable name="spring_stiffness" valueReference="12" causality="parameter" variability="fixed" description="K: suspension spring stiffness (Eq. 26.22); the wheel rate is K*gamma (Eq. 26.60)">
      <Real unit="N/m" displayUnit="kN/m" min="0" max="1e9" start="25000"/>
    </ScalarVariable>
    <ScalarVariable name="damping_coefficient" valueReference="13" causality="parameter" variability="fixed" description="c: shock-absorber damping coefficient (Eq. 26.22); the wheel damping is c*delta (Eq. 26.65)">
      <Real unit="N.s/m" min="0" max="1e7" start="2150"/>
    </ScalarVariable>
    <ScalarVariable name="tire_stiffness" valueReference="14" causality="parameter" variability="fixed" description="P (k_t): radial tire stiffness (Eq. 26.22)">
      <Real unit="N/m" displayUnit="kN/m" min="0" max="1e9" start="100000"/>
    </ScalarVariable>
    <ScalarVariable name="tire_damping" valueReference="15" causality="parameter" variability="fixed" description="c_p: tire damping (Eq. 26.22)">
      <Real unit="N.s/m" min="0" max="1e7" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="kinematics.beta" valueReference="16" causality="parameter" variability="fixed" description="beta: inertial coupling of the suspension kinematics, (df_G/dz)^2 + (dg_G/dz)^2 (Eq. 26.55); 0 for a straight vertical guide; enters the mass matrix of Eq. 26.56">
      <Real unit="1" min="0" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="kinematics.gamma" valueReference="17" causality="parameter" variability="fixed" description="gamma: spring reduction factor of the suspension kinematics (Eq. 26.59, errata: squared term in Eq. 26.58); wheel rate = K*gamma">
      <Real unit="1" min="0" max="1e4" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="kinematics.delta" valueReference="18" causality="parameter" variability="fixed" description="delta: damper reduction factor of the suspension kinematics (Eq. 26.64); wheel damping = c*delta">
      <Real unit="1" min="0" max="1e4" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="body.z" valueReference="20" causality="output" variability="continuous" initial="exact" description="z_s: sprung-mass displacement from static equilibrium, inertial frame (Eq. 26.22); state, start value = initial condition">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="body.v" valueReference="21" causality="output" variability="continuous" initial="exact" description="dz_s/dt: sprung-mass vertical velocity; state, start value = initial condition">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="body.a" valueReference="22" causality="output" variability="continuous" initial="calculated" description="d2z_s/dt2: sprung-mass vertical acceleration, the comfort output (Eqs. 26.22, 26.32)">
      <Real unit="m/s2" displayUnit="g"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.z" valueReference="23" causality="output" variability="continuous" initial="exact" description="z_u: unsprung-mass displacement from static equilibrium (Eq. 26.22); state, start value = initial condition">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.v" valueReference="24" causality="output" variability="continuous" initial="exact" description="dz_u/dt: unsprung-mass vertical velocity; state, start value = initial condition">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.a" valueReference="25" causality="output" variability="continuous" initial="calculated" description="d2z_u/dt2: unsprung-mass vertical acceleration (Eq. 26.22)">
      <Real unit="m/s2" displayUnit="g"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.deflection" valueReference="26" causality="output" variability="continuous" initial="calculated" description="z_u - z_s: suspension deflection at the wheel, positive in jounce (compression)">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.deflection_rate" valueReference="27" causality="output" variability="continuous" initial="calculated" description="dz_u/dt - dz_s/dt: suspension deflection rate, positive in jounce (the integrand of the IRI, Eq. 26.34 with errata)">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.spring_force" valueReference="28" causality="output" variability="continuous" initial="calculated" description="K*gamma*(z_u - z_s): dynamic spring force reduced to the wheel, positive in compression (Eq. 26.60)">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.damper_force" valueReference="29" causality="output" variability="continuous" initial="calculated" description="c*delta*(dz_u/dt - dz_s/dt): damper force reduced to the wheel, positive in compression (Eq. 26.65)">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="tire.deflection" valueReference="30" causality="output" variability="continuous" initial="calculated" description="h - z_u: dynamic tire deflection, positive in compression">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="tire.force" valueReference="31" causality="output" variability="continuous" initial="calculated" description="F_z = P*(h - z_u) + c_p*(dh/dt - dz_u/dt): dynamic component of the vertical tire load, positive in compression (Eq. 26.25)">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.enabled" valueReference="50" causality="parameter" variability="fixed" description="Compute the comfort statistics (comfort.*, tire.force_rms, suspension.travel_*; issue 10) exactly over each step, with the ISO 2631-1 W_k filter appended to the state. Off: the bare exact step, those outputs 0">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="gravity" valueReference="300" causality="parameter" variability="fixed" description="g: gravitational acceleration, for the static tire load (m_s + m_u) g (tire.total_force, the unilateral tire, the comfort figures against the static load)">
      <Real unit="m/s2" min="0" max="100" start="9.81"/>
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
    <ScalarVariable name="comfort.body.running_rms" valueReference="360" causality="output" variability="continuous" initial="calculated" description="Running r.m.s. of comfort.body.a_w now: sqrt((1/tau) integral of a_w^2(u) exp((u - t)/tau) du), the exponential form with tau = 1 s integration time (ISO 2631-1 6.3.1), exact over each step; its maximum over the run is comfort.body.mtvv; 0 while comfort.enabled is false">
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
    <ScalarVariable name="suspension.travel_accumulated" valueReference="66" causality="output" variability="continuous" initial="calculated" description="Accumulated suspension travel, integral of |dz_s/dt - dz_u/dt (body against wheel)| dt since the start (Eq. 26.34, errata), exact over each step; 0 while comfort.enabled is false">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.travel_max_jounce" valueReference="67" causality="output" variability="continuous" initial="calculated" description="Largest suspension.deflection in jounce since the start, max(0, max deflection); 0 while comfort.enabled is false">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.travel_max_rebound" valueReference="68" causality="output" variability="continuous" initial="calculated" description="Largest suspension travel in rebound since the start, max(0, -min suspension.deflection); 0 while comfort.enabled is false">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="natural_frequency_1" valueReference="40" causality="calculatedParameter" variability="fixed" initial="calculated" description="f_1: first undamped natural frequency (sprung-mass mode), det(K - w^2 M) = 0 with Eqs. 26.56, 26.60">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="natural_frequency_2" valueReference="41" causality="calculatedParameter" variability="fixed" initial="calculated" description="f_2: second undamped natural frequency (wheel-hop mode)">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="damping_ratio" valueReference="42" causality="calculatedParameter" variability="fixed" initial="calculated" description="zeta = c*delta / (2 sqrt(K*gamma*m_s)): suspension damping over critical damping (Eq. 26.14)">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="optimum_damping" valueReference="43" causality="calculatedParameter" variability="fixed" initial="calculated" description="c_opt = sqrt(K m_s / 2) sqrt((P + 2K)/P) (Eq. 26.29), with K*gamma for K, divided by delta: the damper coefficient for optimum comfort">
      <Real unit="N.s/m"/>
    </ScalarVariable>
    <ScalarVariable name="damping_to_optimum_ratio" valueReference="44" causality="calculatedParameter" variability="fixed" initial="calculated" description="c / c_opt (Eq. 26.29)">
      <Real unit="1"/>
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
    <ScalarVariable name="tire.force_rms_ratio" valueReference="304" causality="output" variability="continuous" initial="calculated" description="tire.force_rms over the static tire load (sprung_mass + unsprung_mass) gravity (the road-holding figure of Eqs. 26.30-26.33); 0 while comfort.enabled is false">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="tire.load_min" valueReference="305" causality="output" variability="continuous" initial="calculated" description="Smallest total tire load since the start: the static load (sprung_mass + unsprung_mass) gravity plus the smallest tire.force (positive in compression); negative: the linear tire would pull (lift-off); 0 while comfort.enabled is false">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tire.lift_off_margin" valueReference="306" causality="output" variability="continuous" initial="calculated" description="tire.load_min over the static load (sprung_mass + unsprung_mass) gravity: 1 no dynamic load, 0 lift-off; 0 while comfort.enabled is false">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="damper.kind" valueReference="200" causality="parameter" variability="fixed" description="Shock-absorber characteristic (section 26.7.1; issue 11): 0 linear (damping_coefficient, the exact linear step), 1 bilinear Eq. 26.131 with damper.asymmetry, 2 the nonlinear second absorber of Fig. 26.41 (Eq. 26.130: damping_coefficient, damper.sqrt_force, damper.linear_deviation, damper.blow_off_velocity), 3 the measured table damper.table. Any value but 0, and any other nonlinear element, integrates with event location at the tolerance of fmi2SetupExperiment (an Integer, not an Enumeration: libcosim ignores Enumeration variables)">
      <Integer min="0" max="3" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="damper.asymmetry" valueReference="201" causality="parameter" variability="fixed" description="mu: asymmetry of the bilinear damper, Eq. 26.131 (errata for Eq. 26.153: stiffer in rebound): c (1 - mu) in jounce, c (1 + mu) in rebound; jounce at 80 % of rebound is mu = 1/9; Fig. 26.41a: 0.3846, Example 26.13: 0.65">
      <Real unit="1" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="damper.sqrt_force" valueReference="202" causality="parameter" variability="fixed" description="a: square-root term of the Fig. 26.41 second absorber, a sqrt(|v| / (1 m/s)) in rebound (Eq. 26.130: f_o + f_e = 2 a sqrt|v| in rebound; Fig. 26.41: 268.6 N)">
      <Real unit="N" min="0" max="1e6" start="268.6"/>
    </ScalarVariable>
    <ScalarVariable name="damper.linear_deviation" valueReference="203" causality="parameter" variability="fixed" description="b: linear deviation of the Fig. 26.41 second absorber: the jounce slope is damping_coefficient - 2 b (Eq. 26.130; Fig. 26.41: 350 Ns/m with c = 1000 Ns/m)">
      <Real unit="N.s/m" min="0" max="1e7" start="350"/>
    </ScalarVariable>
    <ScalarVariable name="damper.blow_off_velocity" valueReference="204" causality="parameter" variability="fixed" description="v_b: below it the square-root term of the Fig. 26.41 absorber is the chord a |v| / sqrt(v_b (1 m/s)) (bleed orifice before the valve opens; continuous at v_b); 0: the chapter's pure square root">
      <Real unit="m/s" min="0" max="10" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="damper.table" valueReference="205" causality="parameter" variability="fixed" description="Measured damper characteristic (damper.kind = 3): CSV of velocity [m/s] (positive in jounce) and force [N] (positive in compression) at the damper, a file in the FMU's resources/ or an absolute path; velocities increasing, forces not decreasing, force 0 at rest; linear interpolation (continuous F), checked at fmi2ExitInitializationMode (errors name the file and line)">
      <String start="example_damper.csv"/>
    </ScalarVariable>
    <ScalarVariable name="friction.force" valueReference="206" causality="parameter" variability="fixed" description="F_f: dry (Coulomb) friction of the suspension at the wheel, Example 26.13 (60 N): sticks while the spring, damper and stops need less than F_f, slips otherwise; 0: none">
      <Real unit="N" min="0" max="1e6" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="bump_stop.clearance" valueReference="207" causality="parameter" variability="fixed" description="Jounce travel (suspension.deflection) at which the bump stop starts to act">
      <Real unit="m" displayUnit="mm" min="0" max="10" start="0.08"/>
    </ScalarVariable>
    <ScalarVariable name="bump_stop.stiffness" valueReference="208" causality="parameter" variability="fixed" description="k_b: progressive bump stop, force k_b e^2 beyond the clearance e (no jump of stiffness at contact); 0: no bump stop">
      <Real unit="N/m2" min="0" max="1e12" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="rebound_stop.clearance" valueReference="209" causality="parameter" variability="fixed" description="Rebound travel (-suspension.deflection) at which the rebound stop starts to act">
      <Real unit="m" displayUnit="mm" min="0" max="10" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="rebound_stop.stiffness" valueReference="210" causality="parameter" variability="fixed" description="k_r: progressive rebound stop, force k_r e^2 beyond the clearance e; 0: no rebound stop">
      <Real unit="N/m2" min="0" max="1e12" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tire.unilateral" valueReference="211" causality="parameter" variability="fixed" description="The tire pushes but never pulls (issue 11): total force (m_s + m_u) g + tire.force, the wheel leaves the road when it would be negative and lands again; gravity enters only then. False: the chapter's linear tire">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.stop_force" valueReference="220" causality="output" variability="continuous" initial="calculated" description="Force of the bump (positive) and rebound (negative) stops at the wheel; 0 in the linear variant">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.friction_force" valueReference="221" causality="output" variability="continuous" initial="calculated" description="Dry friction force at the wheel, positive in compression: +-F_f while slipping, the force that holds the suspension while sticking; 0 in the linear variant">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="friction.sticking" valueReference="222" causality="output" variability="discrete" initial="calculated" description="true while dry friction locks the suspension (stick), false while it slips (always false without friction.force); a discrete output: its value at each communication point">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="suspension.dissipated_energy" valueReference="223" causality="output" variability="continuous" initial="calculated" description="Energy dissipated since the start by the nonlinear damper, the dry friction and the tire damping (integrated with the state); 0 in the linear variant">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="tire.total_force" valueReference="224" causality="output" variability="continuous" initial="calculated" description="Total vertical tire load, positive in compression: the static load (m_s + m_u) g ((sprung_mass + unsprung_mass) gravity) plus tire.force, in every variant; with tire.unilateral 0 in the air and never negative; with the bilateral tire negative where the tire would have to pull (the lift-off margin's sign)">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="tire.airborne" valueReference="225" causality="output" variability="discrete" initial="calculated" description="true while the wheel is in the air (tire.unilateral), false while the tire touches the road (always false with the bilateral tire); a discrete output: its value at each communication point">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="tire.time_without_contact" valueReference="226" causality="output" variability="continuous" initial="calculated" description="Time spent in the air since the start (tire.unilateral)">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- @fragment road_source.xml -->
  </ModelVariables>
  <ModelStructure>
    <!-- dependent: with a nonlinear element on, the factors change at every switch (stick/slip, contact, damper side) -->
    <Outputs dependenciesKind="dependent">
      <Unknown name="body.z" dependencies=""/>
      <Unknown name="body.v" dependencies="road.h"/>
      <Unknown name="body.a" dependencies="road.h road.h_dot"/>
      <Unknown name="wheel.z" dependencies=""/>
      <Unknown name="wheel.v" dependencies="road.h"/>
      <Unknown name="wheel.a" dependencies="road.h road.h_dot"/>
      <Unknown name="suspension.deflection" dependencies=""/>
      <Unknown name="suspension.deflection_rate" dependencies="road.h"/>
      <Unknown name="suspension.spring_force" dependencies=""/>
      <Unknown name="suspension.damper_force" dependencies="road.h"/>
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
      <Unknown name="suspension.stop_force" dependencies="road.h"/>
      <Unknown name="suspension.friction_force" dependencies="road.h road.h_dot"/>
      <Unknown name="friction.sticking" dependencies=""/>
      <Unknown name="suspension.dissipated_energy" dependencies=""/>
      <Unknown name="tire.total_force" dependencies="road.h road.h_dot"/>
      <Unknown name="tire.airborne" dependencies=""/>
      <Unknown name="tire.time_without_contact" dependencies=""/>
    </Outputs>
  </ModelStructure>
</fmiModelDescription>
