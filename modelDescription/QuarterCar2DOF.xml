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
    <!-- @fragment road_source.xml -->
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
      <Unknown name="comfort.body.vdv" dependencies=""/>
      <Unknown name="comfort.body.a_rms" dependencies=""/>
      <Unknown name="tire.force_rms" dependencies=""/>
      <Unknown name="suspension.travel_accumulated" dependencies=""/>
      <Unknown name="suspension.travel_max_jounce" dependencies=""/>
      <Unknown name="suspension.travel_max_rebound" dependencies=""/>
    </Outputs>
  </ModelStructure>
</fmiModelDescription>
