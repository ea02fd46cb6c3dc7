<?xml version="1.0" encoding="UTF-8"?>
<!-- Source of truth for the Roll3DOF FMU's variables (see modelDescription/QuarterCar2DOF.xml). -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="Roll3DOF"
  guid="@GUID@"
  description="Roll with three degrees of freedom (body and two unsprung masses, tire roll stiffness and damping), Eq. 26.127; with zero unsprung roll inertia the reduced first-order form of Eq. 26.128. Defaults: Example 26.12."
  author="ride-comfort FMU project"
  version="0.1.0"
  license="MIT OR Apache-2.0"
  variableNamingConvention="structured">
  <DefaultExperiment startTime="0" stopTime="3" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="road.front.alpha" valueReference="0" causality="input" variability="continuous" description="alpha_t1: transverse slope of the road at the front axle (Eq. 26.119). Linear over a step with slope road.front.alpha_dot, or the derivative set by fmi2SetRealInputDerivatives">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="road.front.alpha_dot" valueReference="1" causality="input" variability="continuous" description="d alpha_t1/dt: rate of the transverse slope at the front axle, the slope of road.front.alpha over the next step (ignored when an input derivative of road.front.alpha was set)">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="road.rear.alpha" valueReference="2" causality="input" variability="continuous" description="alpha_t2: transverse slope of the road at the rear axle (Eq. 26.119). Linear over a step with slope road.rear.alpha_dot, or the derivative set by fmi2SetRealInputDerivatives">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="road.rear.alpha_dot" valueReference="3" causality="input" variability="continuous" description="d alpha_t2/dt: rate of the transverse slope at the rear axle, the slope of road.rear.alpha over the next step (ignored when an input derivative of road.rear.alpha was set)">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="sprung_mass" valueReference="10" causality="parameter" variability="fixed" description="m_s: sprung mass (Eq. 26.119)">
      <Real unit="kg" min="1e-3" max="1e5" start="1080"/>
    </ScalarVariable>
    <ScalarVariable name="roll_inertia" valueReference="11" causality="parameter" variability="fixed" description="J_x: roll moment of inertia of the sprung mass about the roll axis (Eq. 26.119)">
      <Real unit="kg.m2" min="1e-3" max="1e6" start="388.8"/>
    </ScalarVariable>
    <ScalarVariable name="cg_height" valueReference="12" causality="parameter" variability="fixed" description="h_G: height of the centre of mass above the roll axis; the overturning moment is m_s g h_G sin(phi) (Eq. 26.119; Example 26.11: 0.50 m, errata)">
      <Real unit="m" min="0" max="100" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="gravity" valueReference="13" causality="parameter" variability="fixed" description="g: gravitational acceleration (Eq. 26.119)">
      <Real unit="m/s2" min="0" max="100" start="9.81"/>
    </ScalarVariable>
    <ScalarVariable name="front.axle_stiffness" valueReference="14" causality="parameter" variability="fixed" description="K_1: vertical stiffness of the front axle suspension (both springs); roll stiffness chi_1 = K_1 d_1^2 (Eq. 26.123)">
      <Real unit="N/m" displayUnit="kN/m" min="0" max="1e9" start="45000"/>
    </ScalarVariable>
    <ScalarVariable name="front.axle_damping" valueReference="16" causality="parameter" variability="fixed" description="c_1: vertical damping of the front axle (both dampers); roll damping Gamma_1 = c_1 d_1^2 (Eq. 26.123)">
      <Real unit="N.s/m" min="0" max="1e7" start="3820"/>
    </ScalarVariable>
    <ScalarVariable name="front.spring_offset" valueReference="18" causality="parameter" variability="fixed" description="d_1: distance of the front springs and dampers from the symmetry plane (Eq. 26.123; half the spring track)">
      <Real unit="m" min="0" max="100" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="front.anti_roll_bar_stiffness" valueReference="20" causality="parameter" variability="fixed" description="chi_b1: roll stiffness of the front anti-roll bar, added to chi_1 (Example 26.11: 4000 N m/rad at the front in the second case)">
      <Real unit="N.m/rad" min="0" max="1e9" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="rear.axle_stiffness" valueReference="15" causality="parameter" variability="fixed" description="K_2: vertical stiffness of the rear axle suspension (both springs); roll stiffness chi_2 = K_2 d_2^2 (Eq. 26.123)">
      <Real unit="N/m" displayUnit="kN/m" min="0" max="1e9" start="38000"/>
    </ScalarVariable>
    <ScalarVariable name="rear.axle_damping" valueReference="17" causality="parameter" variability="fixed" description="c_2: vertical damping of the rear axle (both dampers); roll damping Gamma_2 = c_2 d_2^2 (Eq. 26.123)">
      <Real unit="N.s/m" min="0" max="1e7" start="2865"/>
    </ScalarVariable>
    <ScalarVariable name="rear.spring_offset" valueReference="19" causality="parameter" variability="fixed" description="d_2: distance of the rear springs and dampers from the symmetry plane (Eq. 26.123; half the spring track)">
      <Real unit="m" min="0" max="100" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="rear.anti_roll_bar_stiffness" valueReference="21" causality="parameter" variability="fixed" description="chi_b2: roll stiffness of the rear anti-roll bar, added to chi_2 (Example 26.11: 4000 N m/rad at the front in the second case)">
      <Real unit="N.m/rad" min="0" max="1e9" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="passenger.height" valueReference="22" causality="parameter" variability="fixed" description="h_p: height of the passenger position above the roll axis (body axes)">
      <Real unit="m" min="-100" max="100" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="passenger.offset" valueReference="23" causality="parameter" variability="fixed" description="y_p: lateral offset of the passenger position from the symmetry plane (body axes)">
      <Real unit="m" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="front.tire_stiffness" valueReference="24" causality="parameter" variability="fixed" description="P: radial stiffness of one front tire; tire roll stiffness chi_p1 = P t^2/2 (Eq. 26.127, Example 26.12 and errata)">
      <Real unit="N/m" displayUnit="kN/m" min="0" max="1e9" start="125000"/>
    </ScalarVariable>
    <ScalarVariable name="front.tire_damping" valueReference="26" causality="parameter" variability="fixed" description="c_p: radial damping of one front tire; Gamma_p1 = c_p t^2/2 (Eq. 26.127; 0 in Eq. 26.128)">
      <Real unit="N.s/m" min="0" max="1e7" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="front.track" valueReference="28" causality="parameter" variability="fixed" description="t: front track (Example 26.12: 1.48 m)">
      <Real unit="m" min="0" max="100" start="1.48"/>
    </ScalarVariable>
    <ScalarVariable name="front.unsprung_roll_inertia" valueReference="60" causality="parameter" variability="fixed" description="J_x1: roll moment of inertia of the front unsprung mass about the roll axis (Eq. 26.127). 0 (default, Eq. 26.128): the axle follows a first-order equation and the model is integrated with the error-controlled ODE path; &gt; 0: exact linear stepping">
      <Real unit="kg.m2" min="0" max="1e5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="rear.tire_stiffness" valueReference="25" causality="parameter" variability="fixed" description="P: radial stiffness of one rear tire; tire roll stiffness chi_p2 = P t^2/2 (Eq. 26.127, Example 26.12 and errata)">
      <Real unit="N/m" displayUnit="kN/m" min="0" max="1e9" start="125000"/>
    </ScalarVariable>
    <ScalarVariable name="rear.tire_damping" valueReference="27" causality="parameter" variability="fixed" description="c_p: radial damping of one rear tire; Gamma_p2 = c_p t^2/2 (Eq. 26.127; 0 in Eq. 26.128)">
      <Real unit="N.s/m" min="0" max="1e7" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="rear.track" valueReference="29" causality="parameter" variability="fixed" description="t: rear track (Example 26.12: 1.48 m)">
      <Real unit="m" min="0" max="100" start="1.48"/>
    </ScalarVariable>
    <ScalarVariable name="rear.unsprung_roll_inertia" valueReference="61" causality="parameter" variability="fixed" description="J_x2: roll moment of inertia of the rear unsprung mass about the roll axis (Eq. 26.127). 0 (default, Eq. 26.128): the axle follows a first-order equation and the model is integrated with the error-controlled ODE path; &gt; 0: exact linear stepping">
      <Real unit="kg.m2" min="0" max="1e5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="body.roll" valueReference="30" causality="output" variability="continuous" initial="exact" description="phi: roll angle of the sprung mass about the roll axis, positive as alpha_t (Eq. 26.127); state, start value = initial condition">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="body.roll_rate" valueReference="31" causality="output" variability="continuous" initial="exact" description="d phi/dt: roll rate of the sprung mass; state, start value = initial condition">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="body.roll_acceleration" valueReference="32" causality="output" variability="continuous" initial="calculated" description="d2 phi/dt2: roll acceleration of the sprung mass">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.front.moment" valueReference="33" causality="output" variability="continuous" initial="calculated" description="M_1 = chi_1 (phi - phi_1) + Gamma_1 (d phi/dt - d phi_1/dt): roll moment of the front suspension (springs, dampers, anti-roll bar) on the body">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.rear.moment" valueReference="34" causality="output" variability="continuous" initial="calculated" description="M_2 = chi_2 (phi - phi_2) + Gamma_2 (d phi/dt - d phi_2/dt): roll moment of the rear suspension (springs, dampers, anti-roll bar) on the body">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="passenger.lateral_acceleration" valueReference="35" causality="output" variability="continuous" initial="calculated" description="a_y = -h_p phi'' - y_p phi'^2: lateral acceleration of the passenger position in body axes (linearised: -h_p phi'')">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="passenger.vertical_acceleration" valueReference="36" causality="output" variability="continuous" initial="calculated" description="a_z = y_p phi'' - h_p phi'^2: vertical acceleration of the passenger position in body axes (linearised: y_p phi'')">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="passenger.lateral_specific_force" valueReference="37" causality="output" variability="continuous" initial="calculated" description="a_y + g sin(phi): lateral specific force felt at the passenger position (what a lateral accelerometer reads) (linearised: -h_p phi'' + g phi)">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.front.roll" valueReference="38" causality="output" variability="continuous" initial="exact" description="phi_1: roll angle of the front unsprung mass (Eq. 26.127); start value = initial condition">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.front.roll_rate" valueReference="39" causality="output" variability="continuous" initial="exact" description="d phi_1/dt: roll rate of the front unsprung mass; start value = initial condition when front.unsprung_roll_inertia &gt; 0 (else it follows from the first-order equation, Eq. 26.128)">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tire.front.moment" valueReference="72" causality="output" variability="continuous" initial="calculated" description="chi_p1 (phi_1 - alpha_t1) + Gamma_p1 (d phi_1/dt - d alpha_t1/dt): roll moment of the front tires on the unsprung mass (Eq. 26.127)">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.rear.roll" valueReference="70" causality="output" variability="continuous" initial="exact" description="phi_2: roll angle of the rear unsprung mass (Eq. 26.127); start value = initial condition">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.rear.roll_rate" valueReference="71" causality="output" variability="continuous" initial="exact" description="d phi_2/dt: roll rate of the rear unsprung mass; start value = initial condition when rear.unsprung_roll_inertia &gt; 0 (else it follows from the first-order equation, Eq. 26.128)">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tire.rear.moment" valueReference="73" causality="output" variability="continuous" initial="calculated" description="chi_p2 (phi_2 - alpha_t2) + Gamma_p2 (d phi_2/dt - d alpha_t2/dt): roll moment of the rear tires on the unsprung mass (Eq. 26.127)">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="front.roll_stiffness" valueReference="40" causality="calculatedParameter" variability="fixed" initial="calculated" description="chi_1 = K_1 d_1^2 + chi_b1: roll stiffness of the front suspension (Eq. 26.123)">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="front.roll_damping" valueReference="42" causality="calculatedParameter" variability="fixed" initial="calculated" description="Gamma_1 = c_1 d_1^2: roll damping of the front suspension (Eq. 26.123)">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="rear.roll_stiffness" valueReference="41" causality="calculatedParameter" variability="fixed" initial="calculated" description="chi_2 = K_2 d_2^2 + chi_b2: roll stiffness of the rear suspension (Eq. 26.123)">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="rear.roll_damping" valueReference="43" causality="calculatedParameter" variability="fixed" initial="calculated" description="Gamma_2 = c_2 d_2^2: roll damping of the rear suspension (Eq. 26.123)">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="roll_frequency" valueReference="44" causality="calculatedParameter" variability="fixed" initial="calculated" description="f_roll = sqrt((chi_1 + chi_2 - m_s g h_G)/J_x)/(2 pi): roll natural frequency with the gravity term (Eq. 26.120; Example 26.11: 1.00 Hz)">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="roll_frequency_without_gravity" valueReference="45" causality="calculatedParameter" variability="fixed" initial="calculated" description="sqrt((chi_1 + chi_2)/J_x)/(2 pi): roll natural frequency without the gravity term (Eq. 26.120; Example 26.11: 1.16 Hz)">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="optimum_roll_damping" valueReference="46" causality="calculatedParameter" variability="fixed" initial="calculated" description="Gamma_opt = sqrt(J_x (chi_1 + chi_2 - m_s g h_G)/2): optimum roll damping with the gravity term (Eq. 26.121; Example 26.11: 1733 N m s/rad)">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="optimum_roll_damping_without_gravity" valueReference="47" causality="calculatedParameter" variability="fixed" initial="calculated" description="sqrt(J_x (chi_1 + chi_2)/2): optimum roll damping without the gravity term (Eq. 26.121; Example 26.11: 2008 N m s/rad)">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="roll_damping_to_optimum_ratio" valueReference="48" causality="calculatedParameter" variability="fixed" initial="calculated" description="(Gamma_1 + Gamma_2)/Gamma_opt, Gamma_opt with the gravity term (Eq. 26.121)">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="roll_gain_on_slope" valueReference="49" causality="calculatedParameter" variability="fixed" initial="calculated" description="phi/alpha_t in steady state on a uniform transverse slope: (chi_1 + chi_2)/(chi_1 + chi_2 - m_s g h_G) (Eq. 26.122); here with suspension and tire in series, s_i = chi_i chi_pi/(chi_i + chi_pi) for chi_i">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="stability_margin" valueReference="50" causality="calculatedParameter" variability="fixed" initial="calculated" description="chi_1 + chi_2 - m_s g h_G: net roll stiffness (Eq. 26.120); a value &lt;= 0 is refused at initialization">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="front.tire_roll_stiffness" valueReference="51" causality="calculatedParameter" variability="fixed" initial="calculated" description="chi_p1 = P t^2/2: roll stiffness of the front tires (Example 26.12: 136.9 kN m/rad; errata)">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="front.tire_roll_damping" valueReference="53" causality="calculatedParameter" variability="fixed" initial="calculated" description="Gamma_p1 = c_p t^2/2: roll damping of the front tires">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="rear.tire_roll_stiffness" valueReference="52" causality="calculatedParameter" variability="fixed" initial="calculated" description="chi_p2 = P t^2/2: roll stiffness of the rear tires (Example 26.12: 136.9 kN m/rad; errata)">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="rear.tire_roll_damping" valueReference="54" causality="calculatedParameter" variability="fixed" initial="calculated" description="Gamma_p2 = c_p t^2/2: roll damping of the rear tires">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="stability_margin_with_tires" valueReference="55" causality="calculatedParameter" variability="fixed" initial="calculated" description="sum chi_i chi_pi/(chi_i + chi_pi) - m_s g h_G: static net roll stiffness with suspension and tires in series; a value &lt;= 0 is refused at initialization">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="roll_frequency_with_tires" valueReference="56" causality="calculatedParameter" variability="fixed" initial="calculated" description="sqrt(stability_margin_with_tires/J_x)/(2 pi): body roll frequency with the tires in series, unsprung inertia neglected">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.enabled" valueReference="310" causality="parameter" variability="fixed" description="Compute the comfort statistics (comfort.*; issue 10) exactly over each step, with the ISO 2631-1 filters appended to the state. Off: the bare step, those outputs 0">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.passenger.lateral.a_w" valueReference="311" causality="output" variability="continuous" initial="calculated" description="a_w: passenger.lateral_acceleration weighted with ISO 2631-1 W_d (Annex A), the filter state integrated with the model; 0 while comfort.enabled is false">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.passenger.lateral.a_w_rms" valueReference="312" causality="output" variability="continuous" initial="calculated" description="r.m.s. of comfort.passenger.lateral.a_w since the start (ISO 2631-1 6.1), exact over each step; 0 while comfort.enabled is false">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.passenger.lateral.mtvv" valueReference="313" causality="output" variability="continuous" initial="calculated" description="MTVV: maximum of the running r.m.s. of comfort.passenger.lateral.a_w, exponential form with 1 s integration time (ISO 2631-1 6.3.1); 0 while comfort.enabled is false">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.passenger.lateral.running_rms" valueReference="360" causality="output" variability="continuous" initial="calculated" description="Running r.m.s. of comfort.passenger.lateral.a_w now: sqrt((1/tau) integral of a_w^2(u) exp((u - t)/tau) du), the exponential form with tau = 1 s integration time (ISO 2631-1 6.3.1), exact over each step; its maximum over the run is comfort.passenger.lateral.mtvv; 0 while comfort.enabled is false">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.passenger.lateral.vdv" valueReference="314" causality="output" variability="continuous" initial="calculated" description="VDV = (integral of a_w^4 dt)^(1/4) of comfort.passenger.lateral.a_w since the start (ISO 2631-1 6.3.2); 0 while comfort.enabled is false">
      <Real unit="m/s1.75"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.passenger.lateral.crest_factor" valueReference="315" causality="output" variability="continuous" initial="calculated" description="Crest factor: peak |comfort.passenger.lateral.a_w| over comfort.passenger.lateral.a_w_rms since the start (ISO 2631-1 6.2); 0 while comfort.enabled is false">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.passenger.lateral.a_rms" valueReference="368" causality="output" variability="continuous" initial="calculated" description="r.m.s. of the unweighted passenger.lateral_acceleration since the start, exact over each step; 0 while comfort.enabled is false">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.passenger.vertical.a_wf" valueReference="316" causality="output" variability="continuous" initial="calculated" description="a_wf: passenger.vertical_acceleration weighted with ISO 2631-1 W_f (motion sickness, Annex A), the filter state integrated with the model; 0 while comfort.enabled is false">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.passenger.vertical.msdv" valueReference="317" causality="output" variability="continuous" initial="calculated" description="MSDV = (integral of a_wf^2 dt)^(1/2) since the start, the motion sickness dose value (ISO 2631-1 9, Annex D); 0 while comfort.enabled is false">
      <Real unit="m/s1.5"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.passenger.vertical.a_w" valueReference="362" causality="output" variability="continuous" initial="calculated" description="a_w: passenger.vertical_acceleration weighted with ISO 2631-1 W_k (Annex A), the filter state integrated with the model; 0 while comfort.enabled is false">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.passenger.vertical.a_w_rms" valueReference="363" causality="output" variability="continuous" initial="calculated" description="r.m.s. of comfort.passenger.vertical.a_w since the start (ISO 2631-1 6.1), exact over each step; 0 while comfort.enabled is false">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.passenger.vertical.running_rms" valueReference="364" causality="output" variability="continuous" initial="calculated" description="Running r.m.s. of comfort.passenger.vertical.a_w now: sqrt((1/tau) integral of a_w^2(u) exp((u - t)/tau) du), the exponential form with tau = 1 s integration time (ISO 2631-1 6.3.1), exact over each step; its maximum over the run is comfort.passenger.vertical.mtvv; 0 while comfort.enabled is false">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.passenger.vertical.mtvv" valueReference="365" causality="output" variability="continuous" initial="calculated" description="MTVV: maximum of the running r.m.s. of comfort.passenger.vertical.a_w, exponential form with 1 s integration time (ISO 2631-1 6.3.1); 0 while comfort.enabled is false">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.passenger.vertical.vdv" valueReference="366" causality="output" variability="continuous" initial="calculated" description="VDV = (integral of a_w^4 dt)^(1/4) of comfort.passenger.vertical.a_w since the start (ISO 2631-1 6.3.2); 0 while comfort.enabled is false">
      <Real unit="m/s1.75"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.passenger.vertical.crest_factor" valueReference="367" causality="output" variability="continuous" initial="calculated" description="Crest factor: peak |comfort.passenger.vertical.a_w| over comfort.passenger.vertical.a_w_rms since the start (ISO 2631-1 6.2); 0 while comfort.enabled is false">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.passenger.vertical.a_rms" valueReference="369" causality="output" variability="continuous" initial="calculated" description="r.m.s. of the unweighted passenger.vertical_acceleration since the start, exact over each step; 0 while comfort.enabled is false">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.roll.a_w" valueReference="320" causality="output" variability="continuous" initial="calculated" description="a_w: body.roll_acceleration weighted with ISO 2631-1 W_e (Annex A), the filter state integrated with the model; 0 while comfort.enabled is false">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.roll.a_w_rms" valueReference="321" causality="output" variability="continuous" initial="calculated" description="r.m.s. of comfort.roll.a_w since the start (ISO 2631-1 6.1), exact over each step; 0 while comfort.enabled is false">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.roll.mtvv" valueReference="322" causality="output" variability="continuous" initial="calculated" description="MTVV: maximum of the running r.m.s. of comfort.roll.a_w, exponential form with 1 s integration time (ISO 2631-1 6.3.1); 0 while comfort.enabled is false">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.roll.running_rms" valueReference="361" causality="output" variability="continuous" initial="calculated" description="Running r.m.s. of comfort.roll.a_w now: sqrt((1/tau) integral of a_w^2(u) exp((u - t)/tau) du), the exponential form with tau = 1 s integration time (ISO 2631-1 6.3.1), exact over each step; its maximum over the run is comfort.roll.mtvv; 0 while comfort.enabled is false">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.roll.vdv" valueReference="323" causality="output" variability="continuous" initial="calculated" description="VDV = (integral of a_w^4 dt)^(1/4) of comfort.roll.a_w since the start (ISO 2631-1 6.3.2); 0 while comfort.enabled is false">
      <Real unit="rad/s1.75"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.roll.crest_factor" valueReference="324" causality="output" variability="continuous" initial="calculated" description="Crest factor: peak |comfort.roll.a_w| over comfort.roll.a_w_rms since the start (ISO 2631-1 6.2); 0 while comfort.enabled is false">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.front.travel_max_jounce" valueReference="370" causality="output" variability="continuous" initial="calculated" description="Largest jounce since the start: max(0, max delta_1), delta_1 = d_1 (phi - phi_1) of the front suspension at the spring offset d_1 (body over unsprung mass, Eq. 26.127), on the side that a positive relative roll compresses (on the other side jounce and rebound swap: the same two figures); the initial deflection counts; 0 while comfort.enabled is false">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.front.travel_max_rebound" valueReference="371" causality="output" variability="continuous" initial="calculated" description="Largest rebound since the start: max(0, -min delta_1), delta_1 = d_1 (phi - phi_1) of the front suspension at the spring offset d_1 (body over unsprung mass, Eq. 26.127), on the side that a positive relative roll compresses (on the other side jounce and rebound swap: the same two figures); the initial deflection counts; 0 while comfort.enabled is false">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.rear.travel_max_jounce" valueReference="372" causality="output" variability="continuous" initial="calculated" description="Largest jounce since the start: max(0, max delta_2), delta_2 = d_2 (phi - phi_2) of the rear suspension at the spring offset d_2 (body over unsprung mass, Eq. 26.127), on the side that a positive relative roll compresses (on the other side jounce and rebound swap: the same two figures); the initial deflection counts; 0 while comfort.enabled is false">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.rear.travel_max_rebound" valueReference="373" causality="output" variability="continuous" initial="calculated" description="Largest rebound since the start: max(0, -min delta_2), delta_2 = d_2 (phi - phi_2) of the rear suspension at the spring offset d_2 (body over unsprung mass, Eq. 26.127), on the side that a positive relative roll compresses (on the other side jounce and rebound swap: the same two figures); the initial deflection counts; 0 while comfort.enabled is false">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tire.front.moment_rms" valueReference="374" causality="output" variability="continuous" initial="calculated" description="r.m.s. of the dynamic tire roll moment tire.front.moment since the start, exact over each step; 0 while comfort.enabled is false">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tire.rear.moment_rms" valueReference="375" causality="output" variability="continuous" initial="calculated" description="r.m.s. of the dynamic tire roll moment tire.rear.moment since the start, exact over each step; 0 while comfort.enabled is false">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tire.front.force_rms" valueReference="376" causality="output" variability="continuous" initial="calculated" description="r.m.s. of the dynamic load of each front tire since the start, tire.front.moment_rms / t: the tire pair's roll moment is carried as equal and opposite loads at +-t/2. No ratio to the static load, smallest total load or lift-off margin: Eq. 26.127 has no static tire load (the split of the sprung mass between the axles and the unsprung masses are not parameters of the roll model); 0 while comfort.enabled is false">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tire.rear.force_rms" valueReference="377" causality="output" variability="continuous" initial="calculated" description="r.m.s. of the dynamic load of each rear tire since the start, tire.rear.moment_rms / t: the tire pair's roll moment is carried as equal and opposite loads at +-t/2. No ratio to the static load, smallest total load or lift-off margin: Eq. 26.127 has no static tire load (the split of the sprung mass between the axles and the unsprung masses are not parameters of the roll model); 0 while comfort.enabled is false">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- @fragment road_source.xml -->
    <!-- @fragment road_wheelbase.xml -->
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown name="body.roll" dependencies=""/>
      <Unknown name="body.roll_rate" dependencies="road.front.alpha road.rear.alpha"/>
      <Unknown name="body.roll_acceleration" dependencies="road.front.alpha road.front.alpha_dot road.rear.alpha road.rear.alpha_dot"/>
      <Unknown name="suspension.front.moment" dependencies="road.front.alpha road.front.alpha_dot road.rear.alpha road.rear.alpha_dot"/>
      <Unknown name="suspension.rear.moment" dependencies="road.front.alpha road.front.alpha_dot road.rear.alpha road.rear.alpha_dot"/>
      <Unknown name="passenger.lateral_acceleration" dependencies="road.front.alpha road.front.alpha_dot road.rear.alpha road.rear.alpha_dot"/>
      <Unknown name="passenger.vertical_acceleration" dependencies="road.front.alpha road.front.alpha_dot road.rear.alpha road.rear.alpha_dot"/>
      <Unknown name="passenger.lateral_specific_force" dependencies="road.front.alpha road.front.alpha_dot road.rear.alpha road.rear.alpha_dot"/>
      <Unknown name="wheel.front.roll" dependencies="road.front.alpha"/>
      <Unknown name="wheel.front.roll_rate" dependencies="road.front.alpha road.front.alpha_dot road.rear.alpha road.rear.alpha_dot"/>
      <Unknown name="tire.front.moment" dependencies="road.front.alpha road.front.alpha_dot road.rear.alpha road.rear.alpha_dot"/>
      <Unknown name="wheel.rear.roll" dependencies="road.rear.alpha"/>
      <Unknown name="wheel.rear.roll_rate" dependencies="road.front.alpha road.front.alpha_dot road.rear.alpha road.rear.alpha_dot"/>
      <Unknown name="tire.rear.moment" dependencies="road.front.alpha road.front.alpha_dot road.rear.alpha road.rear.alpha_dot"/>
      <Unknown name="comfort.passenger.lateral.a_w" dependencies=""/>
      <Unknown name="comfort.passenger.lateral.a_w_rms" dependencies=""/>
      <Unknown name="comfort.passenger.lateral.mtvv" dependencies=""/>
      <Unknown name="comfort.passenger.lateral.running_rms" dependencies=""/>
      <Unknown name="comfort.passenger.lateral.vdv" dependencies=""/>
      <Unknown name="comfort.passenger.lateral.crest_factor" dependencies=""/>
      <Unknown name="comfort.passenger.lateral.a_rms" dependencies=""/>
      <Unknown name="comfort.passenger.vertical.a_wf" dependencies=""/>
      <Unknown name="comfort.passenger.vertical.msdv" dependencies=""/>
      <Unknown name="comfort.passenger.vertical.a_w" dependencies=""/>
      <Unknown name="comfort.passenger.vertical.a_w_rms" dependencies=""/>
      <Unknown name="comfort.passenger.vertical.running_rms" dependencies=""/>
      <Unknown name="comfort.passenger.vertical.mtvv" dependencies=""/>
      <Unknown name="comfort.passenger.vertical.vdv" dependencies=""/>
      <Unknown name="comfort.passenger.vertical.crest_factor" dependencies=""/>
      <Unknown name="comfort.passenger.vertical.a_rms" dependencies=""/>
      <Unknown name="comfort.roll.a_w" dependencies=""/>
      <Unknown name="comfort.roll.a_w_rms" dependencies=""/>
      <Unknown name="comfort.roll.mtvv" dependencies=""/>
      <Unknown name="comfort.roll.running_rms" dependencies=""/>
      <Unknown name="comfort.roll.vdv" dependencies=""/>
      <Unknown name="comfort.roll.crest_factor" dependencies=""/>
      <Unknown name="suspension.front.travel_max_jounce" dependencies=""/>
      <Unknown name="suspension.front.travel_max_rebound" dependencies=""/>
      <Unknown name="suspension.rear.travel_max_jounce" dependencies=""/>
      <Unknown name="suspension.rear.travel_max_rebound" dependencies=""/>
      <Unknown name="tire.front.moment_rms" dependencies=""/>
      <Unknown name="tire.rear.moment_rms" dependencies=""/>
      <Unknown name="tire.front.force_rms" dependencies=""/>
      <Unknown name="tire.rear.force_rms" dependencies=""/>
    </Outputs>
  </ModelStructure>
</fmiModelDescription>
