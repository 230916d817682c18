<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="QuadrotorLinear" guid="{ab53d823-fc17-5480-a769-ce8e4b4471ba}" description="The paper&apos;s simplified linear quadrotor (Bibik et al., WUT): Quadrotor.fmu&apos;s plant trimmed at initialization for the flight condition of trim_speed, trim_climb_rate and trim_track on its load map, linearized there and stepped exactly; Quadrotor.fmu&apos;s variable names and units, absolute outputs" author="quadrotor-fmu developers" version="0.1.0" copyright="Copyright (c) 2026 the quadrotor-fmu developers" license="MIT License (documentation/LICENSE.txt). The embedded load map records third-party data, with their sources in its metadata: airfoil polars (for the default map qprop.c&apos;s, Copyright (c) 2025 Andrea Pavan, MIT License) and propeller geometry and calibration derived from the UIUC Propeller Database (no licence stated; cite UIUC); see data/PROVENANCE.md of the repository" generationTool="quadrotor-fmu 0.1.0" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="QuadrotorLinear" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="m2">
      <BaseUnit m="2"/>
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
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N.s2/rad2">
      <BaseUnit kg="1" m="1" rad="-2"/>
    </Unit>
    <Unit name="N.m.s2/rad2">
      <BaseUnit kg="1" m="2" rad="-2"/>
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
    <ScalarVariable name="omega_cmd_1" valueReference="1" causality="input" variability="continuous" description="Commanded speed of rotor 1 (clamped to [0, omega_max])">
      <Real unit="rad/s" displayUnit="rpm" start="600.0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="omega_1" valueReference="116" causality="output" variability="continuous" initial="calculated" description="Speed of rotor 1 (first-order motor lag)">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="thrust_1" valueReference="120" causality="output" variability="continuous" initial="calculated" description="Thrust of rotor 1 along -z_body">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="torque_1" valueReference="124" causality="output" variability="continuous" initial="calculated" description="Shaft torque of rotor 1 (its reaction yaws the body)">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="omega_cmd_2" valueReference="2" causality="input" variability="continuous" description="Commanded speed of rotor 2 (clamped to [0, omega_max])">
      <Real unit="rad/s" displayUnit="rpm" start="600.0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="omega_2" valueReference="117" causality="output" variability="continuous" initial="calculated" description="Speed of rotor 2 (first-order motor lag)">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="thrust_2" valueReference="121" causality="output" variability="continuous" initial="calculated" description="Thrust of rotor 2 along -z_body">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="torque_2" valueReference="125" causality="output" variability="continuous" initial="calculated" description="Shaft torque of rotor 2 (its reaction yaws the body)">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="omega_cmd_3" valueReference="3" causality="input" variability="continuous" description="Commanded speed of rotor 3 (clamped to [0, omega_max])">
      <Real unit="rad/s" displayUnit="rpm" start="600.0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="omega_3" valueReference="118" causality="output" variability="continuous" initial="calculated" description="Speed of rotor 3 (first-order motor lag)">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="thrust_3" valueReference="122" causality="output" variability="continuous" initial="calculated" description="Thrust of rotor 3 along -z_body">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="torque_3" valueReference="126" causality="output" variability="continuous" initial="calculated" description="Shaft torque of rotor 3 (its reaction yaws the body)">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="omega_cmd_4" valueReference="4" causality="input" variability="continuous" description="Commanded speed of rotor 4 (clamped to [0, omega_max])">
      <Real unit="rad/s" displayUnit="rpm" start="600.0"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="omega_4" valueReference="119" causality="output" variability="continuous" initial="calculated" description="Speed of rotor 4 (first-order motor lag)">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="thrust_4" valueReference="123" causality="output" variability="continuous" initial="calculated" description="Thrust of rotor 4 along -z_body">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="torque_4" valueReference="127" causality="output" variability="continuous" initial="calculated" description="Shaft torque of rotor 4 (its reaction yaws the body)">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="wind_n" valueReference="5" causality="input" variability="continuous" description="Wind velocity, north component (NED: where the air moves to)">
      <Real unit="m/s" min="-250.0" max="250.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="wind_e" valueReference="6" causality="input" variability="continuous" description="Wind velocity, east component (NED)">
      <Real unit="m/s" min="-250.0" max="250.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="wind_d" valueReference="7" causality="input" variability="continuous" description="Wind velocity, down component (NED)">
      <Real unit="m/s" min="-250.0" max="250.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="x" valueReference="100" causality="output" variability="continuous" initial="calculated" description="Position north (NED)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="y" valueReference="101" causality="output" variability="continuous" initial="calculated" description="Position east (NED)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="z" valueReference="102" causality="output" variability="continuous" initial="calculated" description="Position down (NED)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="altitude" valueReference="103" causality="output" variability="continuous" initial="calculated" description="Altitude h = -z">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="u" valueReference="104" causality="output" variability="continuous" initial="calculated" description="Velocity along body x (FRD, relative to NED)">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="v" valueReference="105" causality="output" variability="continuous" initial="calculated" description="Velocity along body y (FRD)">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="w" valueReference="106" causality="output" variability="continuous" initial="calculated" description="Velocity along body z (FRD)">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="p" valueReference="107" causality="output" variability="continuous" initial="calculated" description="Roll rate (body x)">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="q" valueReference="108" causality="output" variability="continuous" initial="calculated" description="Pitch rate (body y)">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="r" valueReference="109" causality="output" variability="continuous" initial="calculated" description="Yaw rate (body z)">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="phi" valueReference="110" causality="output" variability="continuous" initial="calculated" description="Roll angle (ZYX Euler)">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="theta" valueReference="111" causality="output" variability="continuous" initial="calculated" description="Pitch angle (ZYX Euler)">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="psi" valueReference="112" causality="output" variability="continuous" initial="calculated" description="Yaw angle, azimuth (ZYX Euler), in (-pi, pi]">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="v_n" valueReference="113" causality="output" variability="continuous" initial="calculated" description="Velocity north (NED)">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="v_e" valueReference="114" causality="output" variability="continuous" initial="calculated" description="Velocity east (NED)">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="v_d" valueReference="115" causality="output" variability="continuous" initial="calculated" description="Velocity down (NED)">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="acc_x" valueReference="128" causality="output" variability="continuous" initial="calculated" description="Specific force along body x (accelerometer)">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="acc_y" valueReference="129" causality="output" variability="continuous" initial="calculated" description="Specific force along body y (accelerometer)">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="acc_z" valueReference="130" causality="output" variability="continuous" initial="calculated" description="Specific force along body z (accelerometer; -g in hover)">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="inclination" valueReference="131" causality="output" variability="continuous" initial="calculated" description="Inclination gamma of body z from the vertical: cos(gamma) = cos(phi) cos(theta)">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="mass" valueReference="200" causality="parameter" variability="fixed" initial="exact" description="Vehicle mass">
      <Real unit="kg" min="0.001" max="10000.0" start="7.711171"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="Ixx" valueReference="201" causality="parameter" variability="fixed" initial="exact" description="Principal moment of inertia about body x">
      <Real unit="kg.m2" min="1e-9" max="10000.0" start="0.077"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="Iyy" valueReference="202" causality="parameter" variability="fixed" initial="exact" description="Principal moment of inertia about body y">
      <Real unit="kg.m2" min="1e-9" max="10000.0" start="0.077"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="Izz" valueReference="203" causality="parameter" variability="fixed" initial="exact" description="Principal moment of inertia about body z">
      <Real unit="kg.m2" min="1e-9" max="10000.0" start="0.142"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="arm_length" valueReference="204" causality="parameter" variability="fixed" initial="exact" description="Distance from the centre of mass to each rotor axis">
      <Real unit="m" min="0.001" max="10.0" start="0.3"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="layout" valueReference="264" causality="parameter" variability="fixed" initial="exact" description="Rotor layout: 1 x (the paper&apos;s: rotor 1 front-right, 2 rear-right, 3 rear-left, 4 front-left), 2 + (rotor 1 front, 2 right, 3 rear, 4 left), each rotor arm_length from the centre of mass">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="rotor_height" valueReference="265" causality="parameter" variability="fixed" initial="exact" description="Height of the rotor planes above the centre of mass (the hubs at z = -rotor_height in body axes)">
      <Real unit="m" min="0.0" max="10.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="spin_mirrored" valueReference="266" causality="parameter" variability="fixed" initial="exact" description="Spin pattern: false the paper&apos;s (rotors 1 and 3 clockwise seen from above, 2 and 4 counter-clockwise), true mirrored (rotor 1 counter-clockwise)">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="rotor_inertia" valueReference="205" causality="parameter" variability="fixed" initial="exact" description="Spin inertia of one rotor with its motor bell">
      <Real unit="kg.m2" min="0.0" max="1.0" start="0.00035"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="motor_time_constant" valueReference="206" causality="parameter" variability="fixed" initial="exact" description="First-order motor lag time constant (0 = ideal motor)">
      <Real unit="s" min="0.0" max="10.0" start="0.03"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="omega_max" valueReference="207" causality="parameter" variability="fixed" initial="exact" description="Upper limit of rotor speed">
      <Real unit="rad/s" displayUnit="rpm" min="1.0" max="10000.0" start="1200.0"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="rho" valueReference="208" causality="parameter" variability="fixed" initial="exact" description="Air density">
      <Real unit="kg/m3" min="0.001" max="10.0" start="1.225"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="g" valueReference="209" causality="parameter" variability="fixed" initial="exact" description="Gravitational acceleration (along +z NED)">
      <Real unit="m/s2" min="0.0" max="100.0" start="9.80665"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="drag_area_x" valueReference="210" causality="parameter" variability="fixed" initial="exact" description="Fuselage drag area CD*A along body x">
      <Real unit="m2" min="0.0" max="100.0" start="0.5"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="drag_area_y" valueReference="211" causality="parameter" variability="fixed" initial="exact" description="Fuselage drag area CD*A along body y">
      <Real unit="m2" min="0.0" max="100.0" start="0.5"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="drag_area_z" valueReference="212" causality="parameter" variability="fixed" initial="exact" description="Fuselage drag area CD*A along body z">
      <Real unit="m2" min="0.0" max="100.0" start="0.5"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="rotor_model" valueReference="213" causality="parameter" variability="fixed" initial="exact" description="Rotor load model: 1 quadratic (T = k_thrust*Omega^2, Q = k_torque*Omega^2), 2 load map (interpolated in loadmap_file, C1 cubic), 3 blade-element model solved at every evaluation (slow)">
      <Integer min="1" max="3" start="2"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="six_component_loads" valueReference="214" causality="parameter" variability="fixed" initial="exact" description="Use all six rotor loads (true) or the paper&apos;s four: thrust, H-force, torque, rolling moment (false)">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="k_thrust" valueReference="215" causality="parameter" variability="fixed" initial="exact" description="Quadratic thrust coefficient (rotor_model = 1)">
      <Real unit="N.s2/rad2" min="1e-12" max="1.0" start="5.251441325496528e-5"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="k_torque" valueReference="216" causality="parameter" variability="fixed" initial="exact" description="Quadratic torque coefficient (rotor_model = 1)">
      <Real unit="N.m.s2/rad2" min="0.0" max="1.0" start="9.640108333333333e-7"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="loadmap_file" valueReference="217" causality="parameter" variability="fixed" initial="exact" description="Load-map file, relative to the FMU&apos;s resources directory (rotor_model = 2 and 3): binary (loadmap_15x4.bin, the default) or JSON (loadmap_15x4.json, the same map)">
      <String start="loadmap_15x4.bin"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="x0" valueReference="220" causality="parameter" variability="fixed" initial="exact" description="Initial position north (NED)">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="y0" valueReference="221" causality="parameter" variability="fixed" initial="exact" description="Initial position east (NED)">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="z0" valueReference="222" causality="parameter" variability="fixed" initial="exact" description="Initial position down (NED; -altitude)">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="trim_speed" valueReference="300" causality="parameter" variability="fixed" initial="exact" description="Horizontal speed over the ground of the trimmed flight the model is linearized about">
      <Real unit="m/s" min="0.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="trim_climb_rate" valueReference="301" causality="parameter" variability="fixed" initial="exact" description="Rate of climb of the trimmed flight (positive up)">
      <Real unit="m/s" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="trim_track" valueReference="302" causality="parameter" variability="fixed" initial="exact" description="Track over the ground of the trimmed flight, from north towards east; the nose points along it">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="2" dependencies=""/>
      <Unknown index="3" dependencies=""/>
      <Unknown index="4" dependencies=""/>
      <Unknown index="6" dependencies=""/>
      <Unknown index="7" dependencies=""/>
      <Unknown index="8" dependencies=""/>
      <Unknown index="10" dependencies=""/>
      <Unknown index="11" dependencies=""/>
      <Unknown index="12" dependencies=""/>
      <Unknown index="14" dependencies=""/>
      <Unknown index="15" dependencies=""/>
      <Unknown index="16" dependencies=""/>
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
      <Unknown index="31" dependencies=""/>
      <Unknown index="32" dependencies=""/>
      <Unknown index="33" dependencies=""/>
      <Unknown index="34" dependencies=""/>
      <Unknown index="35" dependencies=""/>
      <Unknown index="36" dependencies=""/>
      <Unknown index="37" dependencies=""/>
      <Unknown index="38" dependencies=""/>
      <Unknown index="39" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="2" dependencies="1 5 9 13 17 18 19 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 64 65 66"/>
      <Unknown index="3" dependencies="1 5 9 13 17 18 19 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 64 65 66"/>
      <Unknown index="4" dependencies="1 5 9 13 17 18 19 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 64 65 66"/>
      <Unknown index="6" dependencies="1 5 9 13 17 18 19 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 64 65 66"/>
      <Unknown index="7" dependencies="1 5 9 13 17 18 19 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 64 65 66"/>
      <Unknown index="8" dependencies="1 5 9 13 17 18 19 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 64 65 66"/>
      <Unknown index="10" dependencies="1 5 9 13 17 18 19 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 64 65 66"/>
      <Unknown index="11" dependencies="1 5 9 13 17 18 19 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 64 65 66"/>
      <Unknown index="12" dependencies="1 5 9 13 17 18 19 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 64 65 66"/>
      <Unknown index="14" dependencies="1 5 9 13 17 18 19 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 64 65 66"/>
      <Unknown index="15" dependencies="1 5 9 13 17 18 19 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 64 65 66"/>
      <Unknown index="16" dependencies="1 5 9 13 17 18 19 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 64 65 66"/>
      <Unknown index="20" dependencies="61"/>
      <Unknown index="21" dependencies="62"/>
      <Unknown index="22" dependencies="63"/>
      <Unknown index="23" dependencies="63"/>
      <Unknown index="24" dependencies="1 5 9 13 17 18 19 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 64 65 66"/>
      <Unknown index="25" dependencies="1 5 9 13 17 18 19 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 64 65 66"/>
      <Unknown index="26" dependencies="1 5 9 13 17 18 19 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 64 65 66"/>
      <Unknown index="27" dependencies="1 5 9 13 17 18 19 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 64 65 66"/>
      <Unknown index="28" dependencies="1 5 9 13 17 18 19 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 64 65 66"/>
      <Unknown index="29" dependencies="1 5 9 13 17 18 19 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 64 65 66"/>
      <Unknown index="30" dependencies="1 5 9 13 17 18 19 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 64 65 66"/>
      <Unknown index="31" dependencies="1 5 9 13 17 18 19 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 64 65 66"/>
      <Unknown index="32" dependencies="1 5 9 13 17 18 19 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 64 65 66"/>
      <Unknown index="33" dependencies="1 5 9 13 17 18 19 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 64 65 66"/>
      <Unknown index="34" dependencies="1 5 9 13 17 18 19 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 64 65 66"/>
      <Unknown index="35" dependencies="1 5 9 13 17 18 19 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 64 65 66"/>
      <Unknown index="36" dependencies="1 5 9 13 17 18 19 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 64 65 66"/>
      <Unknown index="37" dependencies="1 5 9 13 17 18 19 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 64 65 66"/>
      <Unknown index="38" dependencies="1 5 9 13 17 18 19 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 64 65 66"/>
      <Unknown index="39" dependencies="1 5 9 13 17 18 19 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 64 65 66"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
