<?xml version="1.0" encoding="UTF-8"?>
<!-- Source of truth for the HalfCarPitch4DOF FMU's variables (see QuarterCar2DOF.xml for the conventions).
     Sign conventions (Eq. 26.67): theta positive when the rear rises, Z_A = Z_s - a theta at the
     front axle, Z_B = Z_s + b theta at the rear; x positions are ahead of the centre of mass. -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="HalfCarPitch4DOF"
  guid="@GUID@"
  description="Half-car heave and pitch with the two unsprung masses and tire compliance (Eq. 26.112; errata: unsprung masses per axle, tire stiffness and damping per tire entering as 2P, 2c_p). Inputs: road height and velocity under the front and rear axle; the master supplies the rear input delayed by l/V. Defaults: Example 26.10."
  author="ride-comfort FMU project"
  version="0.1.0"
  license="MIT OR Apache-2.0"
  variableNamingConvention="structured">
  <DefaultExperiment startTime="0" stopTime="3" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="road.front.h" valueReference="0" causality="input" variability="continuous" description="h_A: road height under the front axle (Eqs. 26.66, 26.112). Linear over a step with slope road.front.h_dot, or the derivative set by fmi2SetRealInputDerivatives">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="road.front.h_dot" valueReference="1" causality="input" variability="continuous" description="dh_A/dt: road vertical velocity under the front axle, the slope of road.front.h over the next step (ignored when an input derivative of road.front.h was set)">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="road.rear.h" valueReference="2" causality="input" variability="continuous" description="h_B: road height under the rear axle. The master supplies the front profile delayed by tau = l/V (Eq. 26.95; errata Eq. 26.96: h_B(t) = h_A(t - tau)). Linear over a step with slope road.rear.h_dot, or the derivative set by fmi2SetRealInputDerivatives">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="road.rear.h_dot" valueReference="3" causality="input" variability="continuous" description="dh_B/dt: road vertical velocity under the rear axle (delayed by l/V like road.rear.h), the slope of road.rear.h over the next step (ignored when an input derivative of road.rear.h was set)">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="sprung_mass" valueReference="10" causality="parameter" variability="fixed" description="m_s: whole sprung mass (Eq. 26.66)">
      <Real unit="kg" min="1e-3" max="1e5" start="1080"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_inertia" valueReference="11" causality="parameter" variability="fixed" description="J_y: pitch moment of inertia of the sprung mass about its centre of mass (Eq. 26.66)">
      <Real unit="kg.m2" min="1e-3" max="1e6" start="1480"/>
    </ScalarVariable>
    <ScalarVariable name="front.axle_distance" valueReference="12" causality="parameter" variability="fixed" description="a: distance of the front axle ahead of the centre of mass (Eq. 26.66)">
      <Real unit="m" min="0" max="100" start="1.064"/>
    </ScalarVariable>
    <ScalarVariable name="rear.axle_distance" valueReference="13" causality="parameter" variability="fixed" description="b: distance of the rear axle behind the centre of mass (Eq. 26.66); wheelbase l = a + b">
      <Real unit="m" min="0" max="100" start="1.596"/>
    </ScalarVariable>
    <ScalarVariable name="front.spring_stiffness" valueReference="14" causality="parameter" variability="fixed" description="K_1: stiffness of the front suspension, whole axle (twice one spring, section 26.5.1)">
      <Real unit="N/m" displayUnit="kN/m" min="0" max="1e9" start="45000"/>
    </ScalarVariable>
    <ScalarVariable name="rear.spring_stiffness" valueReference="15" causality="parameter" variability="fixed" description="K_2: stiffness of the rear suspension, whole axle">
      <Real unit="N/m" displayUnit="kN/m" min="0" max="1e9" start="38000"/>
    </ScalarVariable>
    <ScalarVariable name="front.damping_coefficient" valueReference="16" causality="parameter" variability="fixed" description="c_1: damping of the front suspension, whole axle; default sqrt(K_1 m_1/2) = 3818 N s/m (Eq. 26.89, printed 3,820)">
      <Real unit="N.s/m" min="0" max="1e7" start="3818.4"/>
    </ScalarVariable>
    <ScalarVariable name="rear.damping_coefficient" valueReference="17" causality="parameter" variability="fixed" description="c_2: damping of the rear suspension, whole axle; default sqrt(K_2 m_2/2) = 2865 N s/m (Eq. 26.89)">
      <Real unit="N.s/m" min="0" max="1e7" start="2865.0"/>
    </ScalarVariable>
    <ScalarVariable name="seat.position" valueReference="18" causality="parameter" variability="fixed" description="x_seat: longitudinal position of the passenger seat ahead of the centre of mass (negative behind it), where seat.a is taken (Remark 26.10)">
      <Real unit="m" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="front.unsprung_mass" valueReference="20" causality="parameter" variability="fixed" description="m_1: unsprung mass of the whole front axle (Eq. 26.112; errata Ex. 26.10: 65 kg per axle)">
      <Real unit="kg" min="1e-3" max="1e5" start="65"/>
    </ScalarVariable>
    <ScalarVariable name="rear.unsprung_mass" valueReference="21" causality="parameter" variability="fixed" description="m_2: unsprung mass of the whole rear axle">
      <Real unit="kg" min="1e-3" max="1e5" start="65"/>
    </ScalarVariable>
    <ScalarVariable name="front.tire_stiffness" valueReference="22" causality="parameter" variability="fixed" description="P_1: radial stiffness of one front tire; enters Eq. 26.112 as 2 P_1 (errata Ex. 26.10)">
      <Real unit="N/m" displayUnit="kN/m" min="0" max="1e9" start="125000"/>
    </ScalarVariable>
    <ScalarVariable name="rear.tire_stiffness" valueReference="23" causality="parameter" variability="fixed" description="P_2: radial stiffness of one rear tire; enters Eq. 26.112 as 2 P_2">
      <Real unit="N/m" displayUnit="kN/m" min="0" max="1e9" start="125000"/>
    </ScalarVariable>
    <ScalarVariable name="front.tire_damping" valueReference="24" causality="parameter" variability="fixed" description="c_p1: damping of one front tire; enters Eq. 26.112 as 2 c_p1">
      <Real unit="N.s/m" min="0" max="1e7" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="rear.tire_damping" valueReference="25" causality="parameter" variability="fixed" description="c_p2: damping of one rear tire; enters Eq. 26.112 as 2 c_p2">
      <Real unit="N.s/m" min="0" max="1e7" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="gravity" valueReference="300" causality="parameter" variability="fixed" description="g: gravitational acceleration, for the static tire load (m_s + m_u) g">
      <Real unit="m/s2" min="0" max="100" start="9.81"/>
    </ScalarVariable>
    <ScalarVariable name="body.z" valueReference="30" causality="output" variability="continuous" initial="exact" description="Z_s: heave of the centre of mass from static equilibrium (Eq. 26.66); state, start value = initial condition">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="body.v" valueReference="31" causality="output" variability="continuous" initial="exact" description="dZ_s/dt: heave velocity; state, start value = initial condition">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="body.a" valueReference="32" causality="output" variability="continuous" initial="calculated" description="d2Z_s/dt2: heave acceleration of the centre of mass">
      <Real unit="m/s2" displayUnit="g"/>
    </ScalarVariable>
    <ScalarVariable name="body.pitch" valueReference="33" causality="output" variability="continuous" initial="exact" description="theta: pitch angle, positive when the rear rises (nose down), Eq. 26.67; state, start value = initial condition">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="body.pitch_rate" valueReference="34" causality="output" variability="continuous" initial="exact" description="dtheta/dt: pitch angular velocity; state, start value = initial condition">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="body.pitch_acceleration" valueReference="35" causality="output" variability="continuous" initial="calculated" description="d2theta/dt2: pitch angular acceleration">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.front.z" valueReference="36" causality="output" variability="continuous" initial="calculated" description="Z_A = Z_s - a theta: vertical displacement of the body at the front axle (Eq. 26.67)">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="body.front.v" valueReference="37" causality="output" variability="continuous" initial="calculated" description="dZ_A/dt: vertical velocity of the body at the front axle">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.front.a" valueReference="38" causality="output" variability="continuous" initial="calculated" description="d2Z_A/dt2: vertical acceleration of the body at the front axle">
      <Real unit="m/s2" displayUnit="g"/>
    </ScalarVariable>
    <ScalarVariable name="body.rear.z" valueReference="39" causality="output" variability="continuous" initial="calculated" description="Z_B = Z_s + b theta: vertical displacement of the body at the rear axle (Eq. 26.67)">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="body.rear.v" valueReference="40" causality="output" variability="continuous" initial="calculated" description="dZ_B/dt: vertical velocity of the body at the rear axle">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.rear.a" valueReference="41" causality="output" variability="continuous" initial="calculated" description="d2Z_B/dt2: vertical acceleration of the body at the rear axle">
      <Real unit="m/s2" displayUnit="g"/>
    </ScalarVariable>
    <ScalarVariable name="seat.a" valueReference="42" causality="output" variability="continuous" initial="calculated" description="d2Z_s/dt2 - x_seat d2theta/dt2: vertical acceleration at the passenger seat (Remark 26.10)">
      <Real unit="m/s2" displayUnit="g"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.front.z" valueReference="43" causality="output" variability="continuous" initial="exact" description="Z_1: front unsprung-mass displacement from static equilibrium (Eq. 26.112); state, start value = initial condition">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.front.v" valueReference="44" causality="output" variability="continuous" initial="exact" description="dZ_1/dt: front unsprung-mass velocity; state, start value = initial condition">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.front.a" valueReference="45" causality="output" variability="continuous" initial="calculated" description="d2Z_1/dt2: front unsprung-mass acceleration">
      <Real unit="m/s2" displayUnit="g"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.rear.z" valueReference="46" causality="output" variability="continuous" initial="exact" description="Z_2: rear unsprung-mass displacement from static equilibrium (Eq. 26.112); state, start value = initial condition">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.rear.v" valueReference="47" causality="output" variability="continuous" initial="exact" description="dZ_2/dt: rear unsprung-mass velocity; state, start value = initial condition">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.rear.a" valueReference="48" causality="output" variability="continuous" initial="calculated" description="d2Z_2/dt2: rear unsprung-mass acceleration">
      <Real unit="m/s2" displayUnit="g"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.front.deflection" valueReference="50" causality="output" variability="continuous" initial="calculated" description="Z_1 - Z_A: front suspension deflection, positive in compression">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.front.deflection_rate" valueReference="51" causality="output" variability="continuous" initial="calculated" description="dZ_1/dt - dZ_A/dt: front suspension deflection rate, positive in compression">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.front.force" valueReference="52" causality="output" variability="continuous" initial="calculated" description="K_1 (Z_1 - Z_A) + c_1 (dZ_1/dt - dZ_A/dt): front suspension force, positive in compression (Eq. 26.112)">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.rear.deflection" valueReference="53" causality="output" variability="continuous" initial="calculated" description="Z_2 - Z_B: rear suspension deflection, positive in compression">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.rear.deflection_rate" valueReference="54" causality="output" variability="continuous" initial="calculated" description="dZ_2/dt - dZ_B/dt: rear suspension deflection rate, positive in compression">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.rear.force" valueReference="55" causality="output" variability="continuous" initial="calculated" description="K_2 (Z_2 - Z_B) + c_2 (dZ_2/dt - dZ_B/dt): rear suspension force, positive in compression">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="tire.front.deflection" valueReference="56" causality="output" variability="continuous" initial="calculated" description="h_A - Z_1: front tire deflection, positive in compression">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="tire.front.force" valueReference="57" causality="output" variability="continuous" initial="calculated" description="2 P_1 (h_A - Z_1) + 2 c_p1 (dh_A/dt - dZ_1/dt): dynamic load of the two front tires, positive in compression (Eq. 26.112)">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="tire.rear.deflection" valueReference="58" causality="output" variability="continuous" initial="calculated" description="h_B - Z_2: rear tire deflection, positive in compression">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="tire.rear.force" valueReference="59" causality="output" variability="continuous" initial="calculated" description="2 P_2 (h_B - Z_2) + 2 c_p2 (dh_B/dt - dZ_2/dt): dynamic load of the two rear tires, positive in compression">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="damper.front.kind" valueReference="200" causality="parameter" variability="fixed" description="Shock-absorber characteristic of the front axle (section 26.7.1; issue 11): 0 linear (front.damping_coefficient, the exact linear step), 1 bilinear Eq. 26.131 with damper.front.asymmetry, 2 the nonlinear second absorber of Fig. 26.41 (Eq. 26.130: front.damping_coefficient, damper.front.sqrt_force, damper.front.linear_deviation, damper.front.blow_off_velocity), 3 the measured table damper.front.table. Any value but 0, and any other nonlinear element, integrates with event location at the tolerance of fmi2SetupExperiment (an Integer, not an Enumeration: libcosim ignores Enumeration variables)">
      <Integer min="0" max="3" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="damper.front.asymmetry" valueReference="201" causality="parameter" variability="fixed" description="mu_1: asymmetry of the front bilinear damper, Eq. 26.131 (errata for Eq. 26.153: stiffer in rebound): c_1 (1 - mu_1) in jounce, c_1 (1 + mu_1) in rebound; jounce at 80 % of rebound is mu = 1/9; Fig. 26.41a: 0.3846, Example 26.13: 0.65">
      <Real unit="1" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="damper.front.sqrt_force" valueReference="202" causality="parameter" variability="fixed" description="a: square-root term of the Fig. 26.41 second absorber on the front axle, a sqrt(|v| / (1 m/s)) in rebound (Eq. 26.130: f_o + f_e = 2 a sqrt|v| in rebound; Fig. 26.41: 268.6 N)">
      <Real unit="N" min="0" max="1e6" start="268.6"/>
    </ScalarVariable>
    <ScalarVariable name="damper.front.linear_deviation" valueReference="203" causality="parameter" variability="fixed" description="b: linear deviation of the Fig. 26.41 second absorber on the front axle: the jounce slope is front.damping_coefficient - 2 b (Eq. 26.130; Fig. 26.41: 350 Ns/m with c = 1000 Ns/m)">
      <Real unit="N.s/m" min="0" max="1e7" start="350"/>
    </ScalarVariable>
    <ScalarVariable name="damper.front.blow_off_velocity" valueReference="204" causality="parameter" variability="fixed" description="v_b: below it the square-root term of the front Fig. 26.41 absorber is the chord a |v| / sqrt(v_b (1 m/s)) (bleed orifice before the valve opens; continuous at v_b); 0: the chapter's pure square root">
      <Real unit="m/s" min="0" max="10" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="damper.front.table" valueReference="205" causality="parameter" variability="fixed" description="Measured characteristic of the front damper (damper.front.kind = 3): CSV of velocity [m/s] (positive in jounce) and force [N] (positive in compression) at the damper, a file in the FMU's resources/ or an absolute path; velocities increasing, forces not decreasing, force 0 at rest; linear interpolation (continuous F), checked at fmi2ExitInitializationMode (errors name the file and line); empty: none">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="friction.front.force" valueReference="206" causality="parameter" variability="fixed" description="F_f1: dry (Coulomb) friction of the front suspension at the wheel, Example 26.13 (60 N): sticks while the spring, damper and stops need less than F_f1, slips otherwise; 0: none">
      <Real unit="N" min="0" max="1e6" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="bump_stop.front.clearance" valueReference="207" causality="parameter" variability="fixed" description="Jounce travel (suspension.front.deflection) at which the front bump stop starts to act">
      <Real unit="m" displayUnit="mm" min="0" max="10" start="0.08"/>
    </ScalarVariable>
    <ScalarVariable name="bump_stop.front.stiffness" valueReference="208" causality="parameter" variability="fixed" description="k_b: progressive front bump stop, force k_b e^2 beyond the clearance e (no jump of stiffness at contact); 0: no bump stop">
      <Real unit="N/m2" min="0" max="1e12" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="rebound_stop.front.clearance" valueReference="209" causality="parameter" variability="fixed" description="Rebound travel (-suspension.front.deflection) at which the front rebound stop starts to act">
      <Real unit="m" displayUnit="mm" min="0" max="10" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="rebound_stop.front.stiffness" valueReference="210" causality="parameter" variability="fixed" description="k_r: progressive front rebound stop, force k_r e^2 beyond the clearance e; 0: no rebound stop">
      <Real unit="N/m2" min="0" max="1e12" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tire.front.unilateral" valueReference="211" causality="parameter" variability="fixed" description="The front tires push but never pull (issue 11): total force (m_s b/l + front.unsprung_mass) gravity + tire.front.force, the wheel leaves the road when it would be negative and lands again; gravity enters only then. False: the chapter's linear tire">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="damper.rear.kind" valueReference="212" causality="parameter" variability="fixed" description="Shock-absorber characteristic of the rear axle (section 26.7.1; issue 11): 0 linear (rear.damping_coefficient, the exact linear step), 1 bilinear Eq. 26.131 with damper.rear.asymmetry, 2 the nonlinear second absorber of Fig. 26.41 (Eq. 26.130: rear.damping_coefficient, damper.rear.sqrt_force, damper.rear.linear_deviation, damper.rear.blow_off_velocity), 3 the measured table damper.rear.table. Any value but 0, and any other nonlinear element, integrates with event location at the tolerance of fmi2SetupExperiment (an Integer, not an Enumeration: libcosim ignores Enumeration variables)">
      <Integer min="0" max="3" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="damper.rear.asymmetry" valueReference="213" causality="parameter" variability="fixed" description="mu_2: asymmetry of the rear bilinear damper, Eq. 26.131 (errata for Eq. 26.153: stiffer in rebound): c_2 (1 - mu_2) in jounce, c_2 (1 + mu_2) in rebound; jounce at 80 % of rebound is mu = 1/9; Fig. 26.41a: 0.3846, Example 26.13: 0.65">
      <Real unit="1" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="damper.rear.sqrt_force" valueReference="214" causality="parameter" variability="fixed" description="a: square-root term of the Fig. 26.41 second absorber on the rear axle, a sqrt(|v| / (1 m/s)) in rebound (Eq. 26.130: f_o + f_e = 2 a sqrt|v| in rebound; Fig. 26.41: 268.6 N)">
      <Real unit="N" min="0" max="1e6" start="268.6"/>
    </ScalarVariable>
    <ScalarVariable name="damper.rear.linear_deviation" valueReference="215" causality="parameter" variability="fixed" description="b: linear deviation of the Fig. 26.41 second absorber on the rear axle: the jounce slope is rear.damping_coefficient - 2 b (Eq. 26.130; Fig. 26.41: 350 Ns/m with c = 1000 Ns/m)">
      <Real unit="N.s/m" min="0" max="1e7" start="350"/>
    </ScalarVariable>
    <ScalarVariable name="damper.rear.blow_off_velocity" valueReference="216" causality="parameter" variability="fixed" description="v_b: below it the square-root term of the rear Fig. 26.41 absorber is the chord a |v| / sqrt(v_b (1 m/s)) (bleed orifice before the valve opens; continuous at v_b); 0: the chapter's pure square root">
      <Real unit="m/s" min="0" max="10" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="damper.rear.table" valueReference="217" causality="parameter" variability="fixed" description="Measured characteristic of the rear damper (damper.rear.kind = 3): CSV of velocity [m/s] (positive in jounce) and force [N] (positive in compression) at the damper, a file in the FMU's resources/ or an absolute path; velocities increasing, forces not decreasing, force 0 at rest; linear interpolation (continuous F), checked at fmi2ExitInitializationMode (errors name the file and line); empty: none">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="friction.rear.force" valueReference="218" causality="parameter" variability="fixed" description="F_f2: dry (Coulomb) friction of the rear suspension at the wheel, Example 26.13 (60 N): sticks while the spring, damper and stops need less than F_f2, slips otherwise; 0: none">
      <Real unit="N" min="0" max="1e6" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="bump_stop.rear.clearance" valueReference="219" causality="parameter" variability="fixed" description="Jounce travel (suspension.rear.deflection) at which the rear bump stop starts to act">
      <Real unit="m" displayUnit="mm" min="0" max="10" start="0.08"/>
    </ScalarVariable>
    <ScalarVariable name="bump_stop.rear.stiffness" valueReference="220" causality="parameter" variability="fixed" description="k_b: progressive rear bump stop, force k_b e^2 beyond the clearance e (no jump of stiffness at contact); 0: no bump stop">
      <Real unit="N/m2" min="0" max="1e12" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="rebound_stop.rear.clearance" valueReference="221" causality="parameter" variability="fixed" description="Rebound travel (-suspension.rear.deflection) at which the rear rebound stop starts to act">
      <Real unit="m" displayUnit="mm" min="0" max="10" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="rebound_stop.rear.stiffness" valueReference="222" causality="parameter" variability="fixed" description="k_r: progressive rear rebound stop, force k_r e^2 beyond the clearance e; 0: no rebound stop">
      <Real unit="N/m2" min="0" max="1e12" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tire.rear.unilateral" valueReference="223" causality="parameter" variability="fixed" description="The rear tires push but never pull (issue 11): total force (m_s a/l + rear.unsprung_mass) gravity + tire.rear.force, the wheel leaves the road when it would be negative and lands again; gravity enters only then. False: the chapter's linear tire">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.front.stop_force" valueReference="230" causality="output" variability="continuous" initial="calculated" description="Force of the front bump (positive) and rebound (negative) stops at the wheel; 0 in the linear variant">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.front.friction_force" valueReference="231" causality="output" variability="continuous" initial="calculated" description="Dry friction force of the front suspension at the wheel, positive in compression: +-F_f while slipping, the force that holds the suspension while sticking (both axles' holding forces solved together); 0 in the linear variant">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="friction.front.sticking" valueReference="232" causality="output" variability="discrete" initial="calculated" description="true while dry friction locks the front suspension (stick), false while it slips (always false without friction.front.force); a discrete output: its value at each communication point">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="tire.front.total_force" valueReference="233" causality="output" variability="continuous" initial="calculated" description="Total vertical load of the two front tires, the static load (m_s b/l + front.unsprung_mass) gravity (Eq. 26.78) plus tire.front.force: 0 in the air and never negative with tire.front.unilateral; negative when the linear tire pulls">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="tire.front.airborne" valueReference="234" causality="output" variability="discrete" initial="calculated" description="true while the front wheels are in the air (tire.front.unilateral), false while the tires touch the road (always false with the bilateral tire); a discrete output: its value at each communication point">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="tire.front.time_without_contact" valueReference="235" causality="output" variability="continuous" initial="calculated" description="Time the front wheels spent in the air since the start (tire.front.unilateral)">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.rear.stop_force" valueReference="240" causality="output" variability="continuous" initial="calculated" description="Force of the rear bump (positive) and rebound (negative) stops at the wheel; 0 in the linear variant">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.rear.friction_force" valueReference="241" causality="output" variability="continuous" initial="calculated" description="Dry friction force of the rear suspension at the wheel, positive in compression: +-F_f while slipping, the force that holds the suspension while sticking (both axles' holding forces solved together); 0 in the linear variant">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="friction.rear.sticking" valueReference="242" causality="output" variability="discrete" initial="calculated" description="true while dry friction locks the rear suspension (stick), false while it slips (always false without friction.rear.force); a discrete output: its value at each communication point">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="tire.rear.total_force" valueReference="243" causality="output" variability="continuous" initial="calculated" description="Total vertical load of the two rear tires, the static load (m_s a/l + rear.unsprung_mass) gravity (Eq. 26.78) plus tire.rear.force: 0 in the air and never negative with tire.rear.unilateral; negative when the linear tire pulls">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="tire.rear.airborne" valueReference="244" causality="output" variability="discrete" initial="calculated" description="true while the rear wheels are in the air (tire.rear.unilateral), false while the tires touch the road (always false with the bilateral tire); a discrete output: its value at each communication point">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="tire.rear.time_without_contact" valueReference="245" causality="output" variability="continuous" initial="calculated" description="Time the rear wheels spent in the air since the start (tire.rear.unilateral)">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.dissipated_energy" valueReference="250" causality="output" variability="continuous" initial="calculated" description="Energy dissipated since the start by the nonlinear dampers, the dry friction and the tire damping of both axles (integrated with the state); 0 in the linear variant">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="wheelbase" valueReference="70" causality="calculatedParameter" variability="fixed" initial="calculated" description="l = a + b">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="radius_of_gyration" valueReference="71" causality="calculatedParameter" variability="fixed" initial="calculated" description="r_y = sqrt(J_y/m_s): pitch radius of gyration (Eq. 26.77)">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="dynamic_index" valueReference="72" causality="calculatedParameter" variability="fixed" initial="calculated" description="I_d = r_y^2/(a b) (Eq. 26.69); 1 uncouples the axles into two quarter-cars">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="front.mass_share" valueReference="73" causality="calculatedParameter" variability="fixed" initial="calculated" description="m_1 = m_s b/l: sprung mass carried by the front axle (Eq. 26.78)">
      <Real unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="rear.mass_share" valueReference="74" causality="calculatedParameter" variability="fixed" initial="calculated" description="m_2 = m_s a/l: sprung mass carried by the rear axle (Eq. 26.78)">
      <Real unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="front.quarter_car_frequency" valueReference="75" causality="calculatedParameter" variability="fixed" initial="calculated" description="sqrt(K_1/m_1)/(2 pi): front split quarter-car frequency (Eqs. 26.74, 26.79), rigid tires">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="rear.quarter_car_frequency" valueReference="76" causality="calculatedParameter" variability="fixed" initial="calculated" description="sqrt(K_2/m_2)/(2 pi): rear split quarter-car frequency (Eqs. 26.74, 26.79), rigid tires">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_center_distance" valueReference="77" causality="calculatedParameter" variability="fixed" initial="calculated" description="d = (a K_1 - b K_2)/(K_1 + K_2): pitch centre ahead of the centre of mass (Eq. 26.83)">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="natural_frequency_1" valueReference="78" causality="calculatedParameter" variability="fixed" initial="calculated" description="f_1: lowest undamped natural frequency, det(K - w^2 M) = 0 with Eq. 26.112">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="natural_frequency_2" valueReference="79" causality="calculatedParameter" variability="fixed" initial="calculated" description="f_2: second undamped natural frequency">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="natural_frequency_3" valueReference="90" causality="calculatedParameter" variability="fixed" initial="calculated" description="f_3: third undamped natural frequency (a wheel-hop mode)">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="natural_frequency_4" valueReference="91" causality="calculatedParameter" variability="fixed" initial="calculated" description="f_4: fourth undamped natural frequency (a wheel-hop mode)">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="front.wheel_hop_frequency" valueReference="92" causality="calculatedParameter" variability="fixed" initial="calculated" description="undamped frequency of the wheel-hop mode with the larger front share of unsprung kinetic energy">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="rear.wheel_hop_frequency" valueReference="93" causality="calculatedParameter" variability="fixed" initial="calculated" description="undamped frequency of the other wheel-hop mode">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="bounce_frequency" valueReference="80" causality="calculatedParameter" variability="fixed" initial="calculated" description="undamped frequency of the mainly-bounce body mode: of the two lowest modes, the one with the larger heave share m_s Z_s^2/(m_s Z_s^2 + J_y theta^2)">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_frequency" valueReference="81" causality="calculatedParameter" variability="fixed" initial="calculated" description="undamped frequency of the other of the two lowest (body) modes, mainly pitch">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="bounce_node_position" valueReference="82" causality="calculatedParameter" variability="fixed" initial="calculated" description="node of the bounce mode ahead of the centre of mass, x = Z_s/theta of the mode shape (very large for pure heave, a K_1 = b K_2, Eq. 26.75)">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_node_position" valueReference="83" causality="calculatedParameter" variability="fixed" initial="calculated" description="node of the pitch mode ahead of the centre of mass, x = Z_s/theta of the mode shape (0 for pitch about the centre of mass)">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="olley.front_to_rear_frequency_ratio" valueReference="84" causality="calculatedParameter" variability="fixed" initial="calculated" description="front/rear split quarter-car frequency ratio (Olley rule 1, section 26.5.3: front softer, ratio below 1)">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="olley.bounce_to_pitch_frequency_ratio" valueReference="85" causality="calculatedParameter" variability="fixed" initial="calculated" description="bounce/pitch frequency ratio (Olley rule 2: below 1.2, frequencies close)">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="olley.front_below_rear" valueReference="86" causality="calculatedParameter" variability="fixed" initial="calculated" description="Olley rule 1: front quarter-car frequency below the rear one">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="olley.bounce_below_1_2_pitch" valueReference="87" causality="calculatedParameter" variability="fixed" initial="calculated" description="Olley rule 2: bounce frequency less than 1.2 times the pitch frequency">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="olley.bounce_below_1_3_hz" valueReference="88" causality="calculatedParameter" variability="fixed" initial="calculated" description="Olley rule 3: bounce frequency not above 1.3 Hz">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="olley.pitch_below_1_3_hz" valueReference="89" causality="calculatedParameter" variability="fixed" initial="calculated" description="Olley rule 3: pitch frequency not above 1.3 Hz">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="comfort.enabled" valueReference="310" causality="parameter" variability="fixed" description="Compute the comfort statistics (comfort.*, tire.front.*, tire.rear.* statistics; issue 10) exactly over each step, with the ISO 2631-1 filters appended to the state. Off: the bare step, those outputs 0">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.body.a_w" valueReference="311" causality="output" variability="continuous" initial="calculated" description="a_w: body.a (heave) weighted with ISO 2631-1 W_k (Annex A), the filter state integrated with the model; 0 while comfort.enabled is false">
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
    <ScalarVariable name="comfort.body.crest_factor" valueReference="315" causality="output" variability="continuous" initial="calculated" description="Crest factor: peak |comfort.body.a_w| over comfort.body.a_w_rms since the start (ISO 2631-1 6.2); 0 while comfort.enabled is false">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.body.a_rms" valueReference="316" causality="output" variability="continuous" initial="calculated" description="r.m.s. of the unweighted body.a since the start; 0 while comfort.enabled is false">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.body.a_wf" valueReference="317" causality="output" variability="continuous" initial="calculated" description="a_wf: body.a (heave) weighted with ISO 2631-1 W_f (motion sickness, Annex A), the filter state integrated with the model; 0 while comfort.enabled is false">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.body.msdv" valueReference="318" causality="output" variability="continuous" initial="calculated" description="MSDV = (integral of a_wf^2 dt)^(1/2) since the start, the motion sickness dose value (ISO 2631-1 9, Annex D); 0 while comfort.enabled is false">
      <Real unit="m/s1.5"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.seat.a_w" valueReference="320" causality="output" variability="continuous" initial="calculated" description="a_w: seat.a (at seat.position) weighted with ISO 2631-1 W_k (Annex A), the filter state integrated with the model; 0 while comfort.enabled is false">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.seat.a_w_rms" valueReference="321" causality="output" variability="continuous" initial="calculated" description="r.m.s. of comfort.seat.a_w since the start (ISO 2631-1 6.1), exact over each step; 0 while comfort.enabled is false">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.seat.mtvv" valueReference="322" causality="output" variability="continuous" initial="calculated" description="MTVV: maximum of the running r.m.s. of comfort.seat.a_w, exponential form with 1 s integration time (ISO 2631-1 6.3.1); 0 while comfort.enabled is false">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.seat.running_rms" valueReference="361" causality="output" variability="continuous" initial="calculated" description="Running r.m.s. of comfort.seat.a_w now: sqrt((1/tau) integral of a_w^2(u) exp((u - t)/tau) du), the exponential form with tau = 1 s integration time (ISO 2631-1 6.3.1), exact over each step; its maximum over the run is comfort.seat.mtvv; 0 while comfort.enabled is false">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.seat.vdv" valueReference="323" causality="output" variability="continuous" initial="calculated" description="VDV = (integral of a_w^4 dt)^(1/4) of comfort.seat.a_w since the start (ISO 2631-1 6.3.2); 0 while comfort.enabled is false">
      <Real unit="m/s1.75"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.seat.crest_factor" valueReference="324" causality="output" variability="continuous" initial="calculated" description="Crest factor: peak |comfort.seat.a_w| over comfort.seat.a_w_rms since the start (ISO 2631-1 6.2); 0 while comfort.enabled is false">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.pitch.a_w" valueReference="330" causality="output" variability="continuous" initial="calculated" description="a_w: body.pitch_acceleration weighted with ISO 2631-1 W_e (Annex A), the filter state integrated with the model; 0 while comfort.enabled is false">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.pitch.a_w_rms" valueReference="331" causality="output" variability="continuous" initial="calculated" description="r.m.s. of comfort.pitch.a_w since the start (ISO 2631-1 6.1), exact over each step; 0 while comfort.enabled is false">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.pitch.mtvv" valueReference="332" causality="output" variability="continuous" initial="calculated" description="MTVV: maximum of the running r.m.s. of comfort.pitch.a_w, exponential form with 1 s integration time (ISO 2631-1 6.3.1); 0 while comfort.enabled is false">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.pitch.running_rms" valueReference="362" causality="output" variability="continuous" initial="calculated" description="Running r.m.s. of comfort.pitch.a_w now: sqrt((1/tau) integral of a_w^2(u) exp((u - t)/tau) du), the exponential form with tau = 1 s integration time (ISO 2631-1 6.3.1), exact over each step; its maximum over the run is comfort.pitch.mtvv; 0 while comfort.enabled is false">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.pitch.vdv" valueReference="333" causality="output" variability="continuous" initial="calculated" description="VDV = (integral of a_w^4 dt)^(1/4) of comfort.pitch.a_w since the start (ISO 2631-1 6.3.2); 0 while comfort.enabled is false">
      <Real unit="rad/s1.75"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.pitch.crest_factor" valueReference="334" causality="output" variability="continuous" initial="calculated" description="Crest factor: peak |comfort.pitch.a_w| over comfort.pitch.a_w_rms since the start (ISO 2631-1 6.2); 0 while comfort.enabled is false">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="tire.front.force_rms" valueReference="340" causality="output" variability="continuous" initial="calculated" description="r.m.s. of the dynamic tire load tire.front.force since the start (Eqs. 26.25-26.33); 0 while comfort.enabled is false">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tire.front.force_rms_ratio" valueReference="341" causality="output" variability="continuous" initial="calculated" description="tire.front.force_rms over the static tire load (m_s b/l + front_unsprung_mass) gravity (Eq. 26.78) (the road-holding figure of Eqs. 26.30-26.33); 0 while comfort.enabled is false">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="tire.front.load_min" valueReference="342" causality="output" variability="continuous" initial="calculated" description="Smallest total tire load since the start: the static load (m_s b/l + front_unsprung_mass) gravity (Eq. 26.78) plus the smallest tire.front.force (positive in compression); negative: the linear tire would pull (lift-off); 0 while comfort.enabled is false">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tire.front.lift_off_margin" valueReference="343" causality="output" variability="continuous" initial="calculated" description="tire.front.load_min over the static load (m_s b/l + front_unsprung_mass) gravity (Eq. 26.78): 1 no dynamic load, 0 lift-off; 0 while comfort.enabled is false">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="tire.rear.force_rms" valueReference="344" causality="output" variability="continuous" initial="calculated" description="r.m.s. of the dynamic tire load tire.rear.force since the start (Eqs. 26.25-26.33); 0 while comfort.enabled is false">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tire.rear.force_rms_ratio" valueReference="345" causality="output" variability="continuous" initial="calculated" description="tire.rear.force_rms over the static tire load (m_s a/l + rear_unsprung_mass) gravity (Eq. 26.78) (the road-holding figure of Eqs. 26.30-26.33); 0 while comfort.enabled is false">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="tire.rear.load_min" valueReference="346" causality="output" variability="continuous" initial="calculated" description="Smallest total tire load since the start: the static load (m_s a/l + rear_unsprung_mass) gravity (Eq. 26.78) plus the smallest tire.rear.force (positive in compression); negative: the linear tire would pull (lift-off); 0 while comfort.enabled is false">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tire.rear.lift_off_margin" valueReference="347" causality="output" variability="continuous" initial="calculated" description="tire.rear.load_min over the static load (m_s a/l + rear_unsprung_mass) gravity (Eq. 26.78): 1 no dynamic load, 0 lift-off; 0 while comfort.enabled is false">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.front.travel_max_jounce" valueReference="348" causality="output" variability="continuous" initial="calculated" description="Largest suspension.front.deflection in jounce since the start, max(0, max deflection), located on the exact solution inside each step; 0 while comfort.enabled is false">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.front.travel_max_rebound" valueReference="349" causality="output" variability="continuous" initial="calculated" description="Largest suspension travel of the front axle in rebound since the start, max(0, -min suspension.front.deflection); 0 while comfort.enabled is false">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.rear.travel_max_jounce" valueReference="350" causality="output" variability="continuous" initial="calculated" description="Largest suspension.rear.deflection in jounce since the start, max(0, max deflection), located on the exact solution inside each step; 0 while comfort.enabled is false">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.rear.travel_max_rebound" valueReference="351" causality="output" variability="continuous" initial="calculated" description="Largest suspension travel of the rear axle in rebound since the start, max(0, -min suspension.rear.deflection); 0 while comfort.enabled is false">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- @fragment road_source.xml -->
  </ModelVariables>
  <ModelStructure>
    <!-- dependent: with a nonlinear element on, the factors change at every switch (stick/slip, contact, damper side) -->
    <Outputs dependenciesKind="dependent">
      <Unknown name="body.z" dependencies=""/>
      <Unknown name="body.v" dependencies=""/>
      <Unknown name="body.a" dependencies="road.front.h road.front.h_dot road.rear.h road.rear.h_dot"/>
      <Unknown name="body.pitch" dependencies=""/>
      <Unknown name="body.pitch_rate" dependencies=""/>
      <Unknown name="body.pitch_acceleration" dependencies="road.front.h road.front.h_dot road.rear.h road.rear.h_dot"/>
      <Unknown name="body.front.z" dependencies=""/>
      <Unknown name="body.front.v" dependencies=""/>
      <Unknown name="body.front.a" dependencies="road.front.h road.front.h_dot road.rear.h road.rear.h_dot"/>
      <Unknown name="body.rear.z" dependencies=""/>
      <Unknown name="body.rear.v" dependencies=""/>
      <Unknown name="body.rear.a" dependencies="road.front.h road.front.h_dot road.rear.h road.rear.h_dot"/>
      <Unknown name="seat.a" dependencies="road.front.h road.front.h_dot road.rear.h road.rear.h_dot"/>
      <Unknown name="wheel.front.z" dependencies=""/>
      <Unknown name="wheel.front.v" dependencies="road.front.h"/>
      <Unknown name="wheel.front.a" dependencies="road.front.h road.front.h_dot road.rear.h road.rear.h_dot"/>
      <Unknown name="wheel.rear.z" dependencies=""/>
      <Unknown name="wheel.rear.v" dependencies="road.rear.h"/>
      <Unknown name="wheel.rear.a" dependencies="road.front.h road.front.h_dot road.rear.h road.rear.h_dot"/>
      <Unknown name="suspension.front.deflection" dependencies=""/>
      <Unknown name="suspension.front.deflection_rate" dependencies="road.front.h"/>
      <Unknown name="suspension.front.force" dependencies="road.front.h road.front.h_dot road.rear.h road.rear.h_dot"/>
      <Unknown name="suspension.rear.deflection" dependencies=""/>
      <Unknown name="suspension.rear.deflection_rate" dependencies="road.rear.h"/>
      <Unknown name="suspension.rear.force" dependencies="road.front.h road.front.h_dot road.rear.h road.rear.h_dot"/>
      <Unknown name="tire.front.deflection" dependencies="road.front.h"/>
      <Unknown name="tire.front.force" dependencies="road.front.h road.front.h_dot"/>
      <Unknown name="tire.rear.deflection" dependencies="road.rear.h"/>
      <Unknown name="tire.rear.force" dependencies="road.rear.h road.rear.h_dot"/>
      <Unknown name="comfort.body.a_w" dependencies=""/>
      <Unknown name="comfort.body.a_w_rms" dependencies=""/>
      <Unknown name="comfort.body.mtvv" dependencies=""/>
      <Unknown name="comfort.body.running_rms" dependencies=""/>
      <Unknown name="comfort.body.vdv" dependencies=""/>
      <Unknown name="comfort.body.crest_factor" dependencies=""/>
      <Unknown name="comfort.body.a_rms" dependencies=""/>
      <Unknown name="comfort.body.a_wf" dependencies=""/>
      <Unknown name="comfort.body.msdv" dependencies=""/>
      <Unknown name="comfort.seat.a_w" dependencies=""/>
      <Unknown name="comfort.seat.a_w_rms" dependencies=""/>
      <Unknown name="comfort.seat.mtvv" dependencies=""/>
      <Unknown name="comfort.seat.running_rms" dependencies=""/>
      <Unknown name="comfort.seat.vdv" dependencies=""/>
      <Unknown name="comfort.seat.crest_factor" dependencies=""/>
      <Unknown name="comfort.pitch.a_w" dependencies=""/>
      <Unknown name="comfort.pitch.a_w_rms" dependencies=""/>
      <Unknown name="comfort.pitch.mtvv" dependencies=""/>
      <Unknown name="comfort.pitch.running_rms" dependencies=""/>
      <Unknown name="comfort.pitch.vdv" dependencies=""/>
      <Unknown name="comfort.pitch.crest_factor" dependencies=""/>
      <Unknown name="tire.front.force_rms" dependencies=""/>
      <Unknown name="tire.front.force_rms_ratio" dependencies=""/>
      <Unknown name="tire.front.load_min" dependencies=""/>
      <Unknown name="tire.front.lift_off_margin" dependencies=""/>
      <Unknown name="tire.rear.force_rms" dependencies=""/>
      <Unknown name="tire.rear.force_rms_ratio" dependencies=""/>
      <Unknown name="tire.rear.load_min" dependencies=""/>
      <Unknown name="tire.rear.lift_off_margin" dependencies=""/>
      <Unknown name="suspension.front.travel_max_jounce" dependencies=""/>
      <Unknown name="suspension.front.travel_max_rebound" dependencies=""/>
      <Unknown name="suspension.rear.travel_max_jounce" dependencies=""/>
      <Unknown name="suspension.rear.travel_max_rebound" dependencies=""/>
      <Unknown name="suspension.front.stop_force" dependencies=""/>
      <Unknown name="suspension.front.friction_force" dependencies="road.front.h road.front.h_dot road.rear.h road.rear.h_dot"/>
      <Unknown name="friction.front.sticking" dependencies=""/>
      <Unknown name="tire.front.total_force" dependencies="road.front.h road.front.h_dot"/>
      <Unknown name="tire.front.airborne" dependencies=""/>
      <Unknown name="tire.front.time_without_contact" dependencies=""/>
      <Unknown name="suspension.rear.stop_force" dependencies=""/>
      <Unknown name="suspension.rear.friction_force" dependencies="road.front.h road.front.h_dot road.rear.h road.rear.h_dot"/>
      <Unknown name="friction.rear.sticking" dependencies=""/>
      <Unknown name="tire.rear.total_force" dependencies="road.rear.h road.rear.h_dot"/>
      <Unknown name="tire.rear.airborne" dependencies=""/>
      <Unknown name="tire.rear.time_without_contact" dependencies=""/>
      <Unknown name="suspension.dissipated_energy" dependencies=""/>
    </Outputs>
  </ModelStructure>
</fmiModelDescription>
