<?xml version="1.0" encoding="UTF-8"?>
<!-- Source of truth for the HalfCarPitch2DOF FMU's variables (see QuarterCar2DOF.xml for the conventions).
     Sign conventions (Eq. 26.67): theta positive when the rear rises, Z_A = Z_s - a theta at the
     front axle, Z_B = Z_s + b theta at the rear; x positions are ahead of the centre of mass. -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="HalfCarPitch2DOF"
  guid="@GUID@"
  description="Half-car heave and pitch: beam on two elastic, damped supports with rigid tires (Eq. 26.66), with the optional longitudinal interconnection of Eqs. 26.114-26.118 (off by default). Inputs: road height and velocity under the front and rear axle; the master supplies the rear input delayed by l/V. Defaults: Example 26.7 with the dampers of Example 26.8."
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
    <ScalarVariable name="interconnection.front_stiffness" valueReference="20" causality="parameter" variability="fixed" description="chi_1: stiffness of the front spring of the longitudinal interconnection (Fig. 26.35b, Eqs. 26.114-26.118); 0 = none">
      <Real unit="N/m" displayUnit="kN/m" min="0" max="1e9" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="interconnection.rear_stiffness" valueReference="21" causality="parameter" variability="fixed" description="chi_2: stiffness of the rear spring of the longitudinal interconnection">
      <Real unit="N/m" displayUnit="kN/m" min="0" max="1e9" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="interconnection.front_arm" valueReference="22" causality="parameter" variability="fixed" description="l_1: arm of chi_1 from the hinge of the interconnection beam (Eq. 26.114)">
      <Real unit="m" min="0" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="interconnection.rear_arm" valueReference="23" causality="parameter" variability="fixed" description="l_2: arm of chi_2 from the hinge of the interconnection beam (Eq. 26.114)">
      <Real unit="m" min="0" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="interconnection.hinge_position" valueReference="24" causality="parameter" variability="fixed" description="c: the beam hinge moves by Z_s + c theta (Eq. 26.114), i.e. it lies c behind the centre of mass">
      <Real unit="m" min="-100" max="100" start="0"/>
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
    <ScalarVariable name="suspension.front.deflection" valueReference="50" causality="output" variability="continuous" initial="calculated" description="h_A - Z_A: front suspension deflection (rigid tires), positive in compression">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.front.deflection_rate" valueReference="51" causality="output" variability="continuous" initial="calculated" description="dh_A/dt - dZ_A/dt: front suspension deflection rate, positive in compression">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.front.force" valueReference="52" causality="output" variability="continuous" initial="calculated" description="K_1 (h_A - Z_A) + c_1 (dh_A/dt - dZ_A/dt): front suspension force, positive in compression (Eq. 26.66)">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.rear.deflection" valueReference="53" causality="output" variability="continuous" initial="calculated" description="h_B - Z_B: rear suspension deflection, positive in compression">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.rear.deflection_rate" valueReference="54" causality="output" variability="continuous" initial="calculated" description="dh_B/dt - dZ_B/dt: rear suspension deflection rate, positive in compression">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.rear.force" valueReference="55" causality="output" variability="continuous" initial="calculated" description="K_2 (h_B - Z_B) + c_2 (dh_B/dt - dZ_B/dt): rear suspension force, positive in compression">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="interconnection.front.force" valueReference="56" causality="output" variability="continuous" initial="calculated" description="force of spring chi_1 on the front wheel, positive in compression: chi l_2/(l_1+l_2) [(l_2 h_A + l_1 h_B)/(l_1+l_2) - (Z_s + c theta)] (Eqs. 26.116-26.118, wheels at the road)">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="interconnection.rear.force" valueReference="57" causality="output" variability="continuous" initial="calculated" description="force of spring chi_2 on the rear wheel, positive in compression: chi l_1/(l_1+l_2) [(l_2 h_A + l_1 h_B)/(l_1+l_2) - (Z_s + c theta)]">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="tire.front.force" valueReference="58" causality="output" variability="continuous" initial="calculated" description="dynamic load of the front tires (rigid tires): suspension.front.force + interconnection.front.force">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="tire.rear.force" valueReference="59" causality="output" variability="continuous" initial="calculated" description="dynamic load of the rear tires: suspension.rear.force + interconnection.rear.force">
      <Real unit="N" displayUnit="kN"/>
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
    <ScalarVariable name="front.quarter_car_frequency" valueReference="75" causality="calculatedParameter" variability="fixed" initial="calculated" description="sqrt(K_1/m_1)/(2 pi): front split quarter-car frequency (Eqs. 26.74, 26.79)">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="rear.quarter_car_frequency" valueReference="76" causality="calculatedParameter" variability="fixed" initial="calculated" description="sqrt(K_2/m_2)/(2 pi): rear split quarter-car frequency (Eqs. 26.74, 26.79)">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_center_distance" valueReference="77" causality="calculatedParameter" variability="fixed" initial="calculated" description="d = (a K_1 - b K_2)/(K_1 + K_2): pitch centre ahead of the centre of mass (Eq. 26.83)">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="natural_frequency_1" valueReference="78" causality="calculatedParameter" variability="fixed" initial="calculated" description="f_1: lowest undamped natural frequency, det(K - w^2 M) = 0">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="natural_frequency_2" valueReference="79" causality="calculatedParameter" variability="fixed" initial="calculated" description="f_2: second undamped natural frequency">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="bounce_frequency" valueReference="80" causality="calculatedParameter" variability="fixed" initial="calculated" description="undamped frequency of the body mode that is mainly bounce (larger heave share m_s Z_s^2 of the body kinetic energy; node outside the wheelbase, Fig. 26.28a)">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_frequency" valueReference="81" causality="calculatedParameter" variability="fixed" initial="calculated" description="undamped frequency of the body mode that is mainly pitch (Fig. 26.28b)">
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
    <ScalarVariable name="interconnection.stiffness" valueReference="90" causality="calculatedParameter" variability="fixed" initial="calculated" description="chi = chi_1 chi_2 (l_1 + l_2)^2/(l_1^2 chi_1 + l_2^2 chi_2): interconnection stiffness added in Eq. 26.118 (0 without it)">
      <Real unit="N/m"/>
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
    <ScalarVariable name="tire.front.force_rms_ratio" valueReference="341" causality="output" variability="continuous" initial="calculated" description="tire.front.force_rms over the static tire load m_s b/l gravity (sprung mass share of the front axle, Eq. 26.78) (the road-holding figure of Eqs. 26.30-26.33); 0 while comfort.enabled is false">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="tire.front.load_min" valueReference="342" causality="output" variability="continuous" initial="calculated" description="Smallest total tire load since the start: the static load m_s b/l gravity (sprung mass share of the front axle, Eq. 26.78) plus the smallest tire.front.force (positive in compression); negative: the linear tire would pull (lift-off); 0 while comfort.enabled is false">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tire.front.lift_off_margin" valueReference="343" causality="output" variability="continuous" initial="calculated" description="tire.front.load_min over the static load m_s b/l gravity (sprung mass share of the front axle, Eq. 26.78): 1 no dynamic load, 0 lift-off; 0 while comfort.enabled is false">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="tire.rear.force_rms" valueReference="344" causality="output" variability="continuous" initial="calculated" description="r.m.s. of the dynamic tire load tire.rear.force since the start (Eqs. 26.25-26.33); 0 while comfort.enabled is false">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tire.rear.force_rms_ratio" valueReference="345" causality="output" variability="continuous" initial="calculated" description="tire.rear.force_rms over the static tire load m_s a/l gravity (rear share, Eq. 26.78) (the road-holding figure of Eqs. 26.30-26.33); 0 while comfort.enabled is false">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="tire.rear.load_min" valueReference="346" causality="output" variability="continuous" initial="calculated" description="Smallest total tire load since the start: the static load m_s a/l gravity (rear share, Eq. 26.78) plus the smallest tire.rear.force (positive in compression); negative: the linear tire would pull (lift-off); 0 while comfort.enabled is false">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tire.rear.lift_off_margin" valueReference="347" causality="output" variability="continuous" initial="calculated" description="tire.rear.load_min over the static load m_s a/l gravity (rear share, Eq. 26.78): 1 no dynamic load, 0 lift-off; 0 while comfort.enabled is false">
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
    <Outputs>
      <Unknown name="body.z" dependencies=""/>
      <Unknown name="body.v" dependencies="road.front.h road.rear.h"/>
      <Unknown name="body.a" dependencies="road.front.h road.front.h_dot road.rear.h road.rear.h_dot"/>
      <Unknown name="body.pitch" dependencies=""/>
      <Unknown name="body.pitch_rate" dependencies="road.front.h road.rear.h"/>
      <Unknown name="body.pitch_acceleration" dependencies="road.front.h road.front.h_dot road.rear.h road.rear.h_dot"/>
      <Unknown name="body.front.z" dependencies=""/>
      <Unknown name="body.front.v" dependencies="road.front.h road.rear.h"/>
      <Unknown name="body.front.a" dependencies="road.front.h road.front.h_dot road.rear.h road.rear.h_dot"/>
      <Unknown name="body.rear.z" dependencies=""/>
      <Unknown name="body.rear.v" dependencies="road.front.h road.rear.h"/>
      <Unknown name="body.rear.a" dependencies="road.front.h road.front.h_dot road.rear.h road.rear.h_dot"/>
      <Unknown name="seat.a" dependencies="road.front.h road.front.h_dot road.rear.h road.rear.h_dot"/>
      <Unknown name="suspension.front.deflection" dependencies="road.front.h"/>
      <Unknown name="suspension.front.deflection_rate" dependencies="road.front.h road.front.h_dot road.rear.h"/>
      <Unknown name="suspension.front.force" dependencies="road.front.h road.front.h_dot road.rear.h"/>
      <Unknown name="suspension.rear.deflection" dependencies="road.rear.h"/>
      <Unknown name="suspension.rear.deflection_rate" dependencies="road.front.h road.rear.h road.rear.h_dot"/>
      <Unknown name="suspension.rear.force" dependencies="road.front.h road.rear.h road.rear.h_dot"/>
      <Unknown name="interconnection.front.force" dependencies="road.front.h road.rear.h"/>
      <Unknown name="interconnection.rear.force" dependencies="road.front.h road.rear.h"/>
      <Unknown name="tire.front.force" dependencies="road.front.h road.front.h_dot road.rear.h"/>
      <Unknown name="tire.rear.force" dependencies="road.front.h road.rear.h road.rear.h_dot"/>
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
    </Outputs>
  </ModelStructure>
</fmiModelDescription>
