<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Autopilot" guid="{74d993fe-ee49-5b55-872c-1ab404e38821}" description="Quadrotor flight control system after Bibik et al., WUT (section 3, eqs. 5-14): velocity, flight-level and attitude PID control, control signal formation, inclination and azimuth enhancements" author="quadrotor-fmu developers" version="0.1.0" copyright="Copyright (c) 2026 the quadrotor-fmu developers" license="MIT License (documentation/LICENSE.txt)" generationTool="quadrotor-fmu 0.1.0" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="Autopilot" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="1/s2">
      <BaseUnit s="-2"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
      <DisplayUnit name="rpm" factor="9.549296585513721"/>
    </Unit>
    <Unit name="rad/m">
      <BaseUnit m="-1" rad="1"/>
    </Unit>
    <Unit name="rad.s/m">
      <BaseUnit m="-1" s="1" rad="1"/>
    </Unit>
    <Unit name="rad.s2/m">
      <BaseUnit m="-1" s="2" rad="1"/>
    </Unit>
    <Unit name="rad/(m.s)">
      <BaseUnit m="-1" s="-1" rad="1"/>
    </Unit>
    <Unit name="1/(rad.s)">
      <BaseUnit s="-1" rad="-1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Initialization, reset, FMU-state save and restore"/>
    <Category name="logStatusWarning" description="Values clamped to an envelope and other recoverable anomalies"/>
    <Category name="logStatusError" description="Failed calls: the function, the variable and the fault (always logged)"/>
    <Category name="logStatusFatal" description="Internal failures that make the instance unusable (always logged)"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="10.0" tolerance="1e-6" stepSize="0.001"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="v_n" valueReference="1" causality="input" variability="continuous" description="Measured velocity north (NED)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="v_e" valueReference="2" causality="input" variability="continuous" description="Measured velocity east (NED)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="v_d" valueReference="3" causality="input" variability="continuous" description="Measured velocity down (NED)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="p" valueReference="4" causality="input" variability="continuous" description="Measured roll rate (body x, FRD)">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="q" valueReference="5" causality="input" variability="continuous" description="Measured pitch rate (body y, FRD)">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="r" valueReference="6" causality="input" variability="continuous" description="Measured yaw rate (body z, FRD)">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="phi" valueReference="7" causality="input" variability="continuous" description="Measured roll angle (ZYX Euler)">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="theta" valueReference="8" causality="input" variability="continuous" description="Measured pitch angle (ZYX Euler)">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="psi" valueReference="9" causality="input" variability="continuous" description="Measured yaw angle, azimuth (ZYX Euler)">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="altitude" valueReference="10" causality="input" variability="continuous" description="Measured altitude h = -z">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="mode" valueReference="11" causality="input" variability="discrete" description="Flight mode: 0 velocity (u_ref, v_ref, climb_rate_ref, psi_ref), 1 attitude (phi_ref, theta_ref; altitude and azimuth held)">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="u_ref" valueReference="12" causality="input" variability="continuous" description="Demanded forward velocity in the heading frame (mode 0)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="v_ref" valueReference="13" causality="input" variability="continuous" description="Demanded rightward velocity in the heading frame (mode 0)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="climb_rate_ref" valueReference="14" causality="input" variability="continuous" description="Demanded climb rate, up positive; 0 holds the altitude where it became 0 (both modes)">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="psi_ref" valueReference="15" causality="input" variability="continuous" description="Demanded azimuth (both modes)">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="phi_ref" valueReference="16" causality="input" variability="continuous" description="Demanded roll angle (mode 1; limited to +-80 deg)">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="theta_ref" valueReference="17" causality="input" variability="continuous" description="Demanded pitch angle (mode 1; limited to +-80 deg)">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="omega_cmd_1" valueReference="100" causality="output" variability="discrete" initial="calculated" description="Speed command of rotor 1 (eq. 5, clamped to [omega_min, omega_max]); connect to the plant&apos;s input of the same name">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="omega_cmd_2" valueReference="101" causality="output" variability="discrete" initial="calculated" description="Speed command of rotor 2 (eq. 5, clamped to [omega_min, omega_max]); connect to the plant&apos;s input of the same name">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="omega_cmd_3" valueReference="102" causality="output" variability="discrete" initial="calculated" description="Speed command of rotor 3 (eq. 5, clamped to [omega_min, omega_max]); connect to the plant&apos;s input of the same name">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="omega_cmd_4" valueReference="103" causality="output" variability="discrete" initial="calculated" description="Speed command of rotor 4 (eq. 5, clamped to [omega_min, omega_max]); connect to the plant&apos;s input of the same name">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="phi_demand" valueReference="104" causality="output" variability="discrete" initial="calculated" description="Demanded roll Phi_D (velocity controller in mode 0, phi_ref in mode 1)">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="theta_demand" valueReference="105" causality="output" variability="discrete" initial="calculated" description="Demanded pitch Theta_D (velocity controller in mode 0, theta_ref in mode 1; negative to fly forward)">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="altitude_hold" valueReference="106" causality="output" variability="discrete" initial="calculated" description="Altitude held by the flight-level controller (while climbing: the measured altitude)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="u_phi" valueReference="107" causality="output" variability="discrete" initial="calculated" description="Roll control signal u_Phi (eq. 7)">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="u_theta" valueReference="108" causality="output" variability="discrete" initial="calculated" description="Pitch control signal u_Theta (eq. 7)">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="u_psi" valueReference="109" causality="output" variability="discrete" initial="calculated" description="Yaw control signal u_Psi (eq. 7; azimuth enhancement included, limited to +-max_yaw_command)">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="u_w" valueReference="110" causality="output" variability="discrete" initial="calculated" description="Collective signal u_W of the vertical-speed law (eq. 8), before the inclination compensation">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="delta_omega_gamma" valueReference="111" causality="output" variability="discrete" initial="calculated" description="Inclination compensation Delta_Omega = (1/sqrt(cos(phi) cos(theta)) - 1) omega_hover (eq. 14); added times k_gamma to the collective when enhanced_altitude">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="delta_omega_velocity" valueReference="112" causality="output" variability="discrete" initial="calculated" description="Flight-velocity coupling Delta_Omega_v: the collective increment at which the thrust model (thrust_model_*) at the inflow estimated from v_n, v_e, v_d and the attitude (no wind) gives the hover thrust&apos;s vertical component (with the inclination when enhanced_altitude); added times k_gamma, replacing delta_omega_gamma, when enhanced_velocity">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="omega_hover" valueReference="200" causality="parameter" variability="tunable" initial="exact" description="Rotor speed of hover trim Omega_H (eq. 5)">
      <Real unit="rad/s" displayUnit="rpm" min="0.0" start="600.0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="w_omega" valueReference="201" causality="parameter" variability="tunable" initial="exact" description="Weight of the collective against the cyclic signal (eq. 6), in (0, 1)">
      <Real unit="1" min="0.0" max="1.0" start="0.5"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="omega_min" valueReference="202" causality="parameter" variability="tunable" initial="exact" description="Lower limit of the rotor speed commands">
      <Real unit="rad/s" displayUnit="rpm" min="0.0" start="100.0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="omega_max" valueReference="203" causality="parameter" variability="tunable" initial="exact" description="Upper limit of the rotor speed commands">
      <Real unit="rad/s" displayUnit="rpm" min="0.0" start="1200.0"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="max_tilt" valueReference="204" causality="parameter" variability="tunable" initial="exact" description="Limit of the velocity controller&apos;s roll and pitch demands (each axis), below pi/2">
      <Real unit="rad" displayUnit="deg" min="0.0" max="1.5707963267948966" start="0.5235987755982988"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="kp_u" valueReference="205" causality="parameter" variability="tunable" initial="exact" description="Longitudinal velocity law: pitch demand per m/s of forward-velocity error">
      <Real unit="rad.s/m" min="0.0" start="0.15"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="ki_u" valueReference="206" causality="parameter" variability="tunable" initial="exact" description="Longitudinal velocity law: integral gain (before the adaptive reduction)">
      <Real unit="rad/m" min="0.0" start="0.08"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="kd_u" valueReference="207" causality="parameter" variability="tunable" initial="exact" description="Longitudinal velocity law: gain on the filtered forward acceleration">
      <Real unit="rad.s2/m" min="0.0" start="0.02"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="kp_v" valueReference="208" causality="parameter" variability="tunable" initial="exact" description="Lateral velocity law: roll demand per m/s of rightward-velocity error">
      <Real unit="rad.s/m" min="0.0" start="0.15"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="ki_v" valueReference="209" causality="parameter" variability="tunable" initial="exact" description="Lateral velocity law: integral gain (before the adaptive reduction)">
      <Real unit="rad/m" min="0.0" start="0.08"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="kd_v" valueReference="210" causality="parameter" variability="tunable" initial="exact" description="Lateral velocity law: gain on the filtered rightward acceleration">
      <Real unit="rad.s2/m" min="0.0" start="0.02"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="ki_velocity_error_scale" valueReference="211" causality="parameter" variability="tunable" initial="exact" description="Adaptive integral law of the velocity loops: ki_eff = ki / (1 + (e / ki_velocity_error_scale)^2) for layout 1 (x); layout 2 (+) uses sqrt(2) times this scale (a rotor&apos;s drift falls on one loop there)">
      <Real unit="m/s" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="derivative_time_constant" valueReference="212" causality="parameter" variability="tunable" initial="exact" description="Time constant of the filtered derivatives s/(T s + 1) of the velocity and vertical-speed laws (0: no D action)">
      <Real unit="s" min="0.0" start="0.05"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="kp_h" valueReference="213" causality="parameter" variability="tunable" initial="exact" description="Altitude P law: demanded climb rate per metre of altitude error">
      <Real unit="1/s" min="0.0" start="1.2"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="max_climb_rate" valueReference="214" causality="parameter" variability="tunable" initial="exact" description="Limit of the climb rate demanded by the altitude law">
      <Real unit="m/s" min="0.0" start="3.0"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="kp_w" valueReference="215" causality="parameter" variability="tunable" initial="exact" description="Vertical-speed law: u_W per m/s of climb-rate error">
      <Real unit="rad/m" min="0.0" start="350.0"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="ki_w" valueReference="216" causality="parameter" variability="tunable" initial="exact" description="Vertical-speed law: integral gain">
      <Real unit="rad/(m.s)" min="0.0" start="400.0"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="kd_w" valueReference="217" causality="parameter" variability="tunable" initial="exact" description="Vertical-speed law: gain on the filtered vertical acceleration">
      <Real unit="rad.s/m" min="0.0" start="10.0"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="kp_phi" valueReference="218" causality="parameter" variability="tunable" initial="exact" description="Roll PD: u_Phi per rad of roll error">
      <Real unit="1/s" min="0.0" start="270.0"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="kd_phi" valueReference="219" causality="parameter" variability="tunable" initial="exact" description="Roll PD: u_Phi per rad/s of roll rate p">
      <Real unit="1" min="0.0" start="77.0"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="kp_theta" valueReference="220" causality="parameter" variability="tunable" initial="exact" description="Pitch PD: u_Theta per rad of pitch error">
      <Real unit="1/s" min="0.0" start="270.0"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="kd_theta" valueReference="221" causality="parameter" variability="tunable" initial="exact" description="Pitch PD: u_Theta per rad/s of pitch rate q">
      <Real unit="1" min="0.0" start="77.0"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="kp_psi" valueReference="222" causality="parameter" variability="tunable" initial="exact" description="Yaw PID: u_Psi per rad of wrapped azimuth error">
      <Real unit="1/s" min="0.0" start="600.0"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="ki_psi" valueReference="223" causality="parameter" variability="tunable" initial="exact" description="Yaw PID: integral gain">
      <Real unit="1/s2" min="0.0" start="300.0"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="kd_psi" valueReference="224" causality="parameter" variability="tunable" initial="exact" description="Yaw PID: u_Psi per rad/s of yaw rate r">
      <Real unit="1" min="0.0" start="300.0"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="ki_psi_error_scale" valueReference="231" causality="parameter" variability="tunable" initial="exact" description="Adaptive integral law of the yaw loop: ki_eff = ki_psi / (1 + (e / ki_psi_error_scale)^2)">
      <Real unit="rad" displayUnit="deg" min="0.0" start="0.1"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="max_yaw_command" valueReference="225" causality="parameter" variability="tunable" initial="exact" description="Limit of the yaw control signal u_Psi">
      <Real unit="rad/s" displayUnit="deg/s" min="0.0" start="500.0"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="enhanced_altitude" valueReference="226" causality="parameter" variability="tunable" initial="exact" description="Enhanced flight level: add k_gamma * delta_omega_gamma (eq. 14) to the collective">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="k_gamma" valueReference="227" causality="parameter" variability="tunable" initial="exact" description="Gain of the inclination compensation into the collective (default 1/w_omega: exactly Delta_Omega on every rotor)">
      <Real unit="1" min="0.0" start="2.0"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="enhanced_azimuth" valueReference="228" causality="parameter" variability="tunable" initial="exact" description="Enhanced azimuth: add k_wf * WoF(phi * theta) to the yaw control signal">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="k_wf" valueReference="229" causality="parameter" variability="tunable" initial="exact" description="Gain of the washout-filtered product phi*theta into u_Psi (negative: yaws against the azimuth the attitude change induces)">
      <Real unit="1/(rad.s)" start="-1500.0"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="enhanced_velocity" valueReference="232" causality="parameter" variability="tunable" initial="exact" description="Flight-velocity coupling: add k_gamma * delta_omega_velocity to the collective (replacing delta_omega_gamma when enhanced_altitude is on too); with enhanced_azimuth, the exact yaw-rate target r* = -q tan(phi) times kd_psi replaces k_wf * WoF(phi*theta)">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="thrust_model_radius" valueReference="233" causality="parameter" variability="tunable" initial="exact" description="Rotor radius R of the autopilot&apos;s thrust model T = k_T Omega^2 (1 + c_ax l + c_ax2 l^2 + c_ip2 m^2 + c_axip2 l m^2 + c_ip4 m^4), l = V_ax/(Omega R), m = V_ip/(Omega R)">
      <Real unit="m" min="0.0" start="0.1905"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="thrust_model_c_ax" valueReference="234" causality="parameter" variability="tunable" initial="exact" description="Thrust model: coefficient of the axial inflow ratio V_ax/(Omega R) (V_ax &gt; 0: air enters the disk from above); fitted by quadrotor-fmu fit-autopilot-rotor">
      <Real unit="1" start="-4.78285"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="thrust_model_c_ax2" valueReference="236" causality="parameter" variability="tunable" initial="exact" description="Thrust model: coefficient of the squared axial inflow ratio">
      <Real unit="1" start="-18.13971"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="thrust_model_c_ip2" valueReference="237" causality="parameter" variability="tunable" initial="exact" description="Thrust model: coefficient of the squared advance ratio (V_ip/(Omega R))^2, V_ip the in-plane inflow">
      <Real unit="1" start="13.24727"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="thrust_model_c_axip2" valueReference="239" causality="parameter" variability="tunable" initial="exact" description="Thrust model: coefficient of the axial inflow ratio times the squared advance ratio">
      <Real unit="1" start="-47.37755"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="thrust_model_c_ip4" valueReference="240" causality="parameter" variability="tunable" initial="exact" description="Thrust model: coefficient of the advance ratio to the fourth power">
      <Real unit="1" start="-72.24525"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="layout" valueReference="241" causality="parameter" variability="tunable" initial="exact" description="Rotor layout of the mixer (eq. 7): 1 x (the paper&apos;s: rotor 1 front-right, 2 rear-right, 3 rear-left, 4 front-left), 2 + (rotor 1 front, 2 right, 3 rear, 4 left; roll on rotors 2 and 4, pitch on 1 and 3, weight 0.33*sqrt(2): the moment per unit u_Phi, u_Theta of x)">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="spin_mirrored" valueReference="242" causality="parameter" variability="tunable" initial="exact" description="Spin pattern of the rotors: false the paper&apos;s (rotors 1 and 3 clockwise seen from above), true mirrored (rotor 1 counter-clockwise): the mixer&apos;s yaw column negated">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="washout_time_constant" valueReference="230" causality="parameter" variability="tunable" initial="exact" description="Time constant tau of the washout filter WoF(s) = tau s / (tau s + 1)">
      <Real unit="s" min="0.0" start="0.1"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="18" dependencies=""/>
      <Unknown index="19" dependencies=""/>
      <Unknown index="20" dependencies=""/>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies=""/>
      <Unknown index="29" dependencies=""/>
      <Unknown index="30" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="18" dependencies="31 33 34"/>
      <Unknown index="19" dependencies="31 33 34"/>
      <Unknown index="20" dependencies="31 33 34"/>
      <Unknown index="21" dependencies="31 33 34"/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies="10"/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies=""/>
      <Unknown index="29" dependencies=""/>
      <Unknown index="30" dependencies=""/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
