<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Quadrotor" guid="{e3bb3844-1f42-5db0-8792-9024cb3ff9f9}" description="6-DOF nonlinear quadrotor (x configuration, 15x4 in propellers) after Bibik et al., WUT: per-rotor inflow from body rates and wind, first-order motors, RK4" author="quadrotor-fmu developers" version="0.1.0" copyright="Copyright (c) 2026 the quadrotor-fmu developers" license="MIT License (documentation/LICENSE.txt). The embedded load map records third-party data, with their sources in its metadata: airfoil polars (for the default map qprop.c&apos;s, Copyright (c) 2025 Andrea Pavan, MIT License) and propeller geometry and calibration derived from the UIUC Propeller Database (no licence stated; cite UIUC); see data/PROVENANCE.md of the repository" generationTool="quadrotor-fmu 0.1.0" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="Quadrotor" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="N.s2/rad2">
      <BaseUnit kg="1" m="1" rad="-2"/>
    </Unit>
    <Unit name="N.m.s2/rad2">
      <BaseUnit kg="1" m="2" rad="-2"/>
    </Unit>
    <Unit name="A">
      <BaseUnit A="1"/>
    </Unit>
    <Unit name="A.s">
      <BaseUnit s="1" A="1"/>
    </Unit>
    <Unit name="V">
      <BaseUnit kg="1" m="2" s="-3" A="-1"/>
    </Unit>
    <Unit name="Ohm">
      <BaseUnit kg="1" m="2" s="-3" A="-2"/>
    </Unit>
    <Unit name="F">
      <BaseUnit kg="-1" m="-2" s="4" A="2"/>
    </Unit>
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N.m/A">
      <BaseUnit kg="1" m="2" s="-2" A="-1"/>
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
    <ScalarVariable name="contact_force" valueReference="132" causality="output" variability="continuous" initial="calculated" description="Total normal force of the ground on the landing gear (0 in the air or with ground_contact off)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="kt_factor_1" valueReference="8" causality="input" variability="continuous" description="Torque-constant factor of motor 1: 1 healthy, down to 0 (a fault: with the powertrain it scales Kt and the back-EMF, with the lag model the speed limit by its square root)">
      <Real unit="1" min="0.0" max="1.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="kt_factor_2" valueReference="9" causality="input" variability="continuous" description="Torque-constant factor of motor 2: 1 healthy, down to 0 (a fault: with the powertrain it scales Kt and the back-EMF, with the lag model the speed limit by its square root)">
      <Real unit="1" min="0.0" max="1.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="kt_factor_3" valueReference="10" causality="input" variability="continuous" description="Torque-constant factor of motor 3: 1 healthy, down to 0 (a fault: with the powertrain it scales Kt and the back-EMF, with the lag model the speed limit by its square root)">
      <Real unit="1" min="0.0" max="1.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="kt_factor_4" valueReference="11" causality="input" variability="continuous" description="Torque-constant factor of motor 4: 1 healthy, down to 0 (a fault: with the powertrain it scales Kt and the back-EMF, with the lag model the speed limit by its square root)">
      <Real unit="1" min="0.0" max="1.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="motor_stop_1" valueReference="12" causality="input" variability="continuous" description="Motor 1 stopped when &gt;= 0.5 (a fault: its speed controller gives no voltage, the rotor spins down)">
      <Real unit="1" min="0.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="motor_stop_2" valueReference="13" causality="input" variability="continuous" description="Motor 2 stopped when &gt;= 0.5 (a fault: its speed controller gives no voltage, the rotor spins down)">
      <Real unit="1" min="0.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="motor_stop_3" valueReference="14" causality="input" variability="continuous" description="Motor 3 stopped when &gt;= 0.5 (a fault: its speed controller gives no voltage, the rotor spins down)">
      <Real unit="1" min="0.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="motor_stop_4" valueReference="15" causality="input" variability="continuous" description="Motor 4 stopped when &gt;= 0.5 (a fault: its speed controller gives no voltage, the rotor spins down)">
      <Real unit="1" min="0.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="prop_off_1" valueReference="16" causality="input" variability="continuous" description="Propeller of rotor 1 off when &gt;= 0.5 (a fault: no thrust, torque or other rotor load)">
      <Real unit="1" min="0.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="prop_off_2" valueReference="17" causality="input" variability="continuous" description="Propeller of rotor 2 off when &gt;= 0.5 (a fault: no thrust, torque or other rotor load)">
      <Real unit="1" min="0.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="prop_off_3" valueReference="18" causality="input" variability="continuous" description="Propeller of rotor 3 off when &gt;= 0.5 (a fault: no thrust, torque or other rotor load)">
      <Real unit="1" min="0.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="prop_off_4" valueReference="19" causality="input" variability="continuous" description="Propeller of rotor 4 off when &gt;= 0.5 (a fault: no thrust, torque or other rotor load)">
      <Real unit="1" min="0.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="motor_current_1" valueReference="133" causality="output" variability="continuous" initial="calculated" description="Current of motor 1 (powertrain = true; 0 otherwise)">
      <Real unit="A"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="motor_current_2" valueReference="134" causality="output" variability="continuous" initial="calculated" description="Current of motor 2 (powertrain = true; 0 otherwise)">
      <Real unit="A"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="motor_current_3" valueReference="135" causality="output" variability="continuous" initial="calculated" description="Current of motor 3 (powertrain = true; 0 otherwise)">
      <Real unit="A"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="motor_current_4" valueReference="136" causality="output" variability="continuous" initial="calculated" description="Current of motor 4 (powertrain = true; 0 otherwise)">
      <Real unit="A"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="motor_power_1" valueReference="137" causality="output" variability="continuous" initial="calculated" description="Electrical power of motor 1, voltage times current (powertrain = true; 0 otherwise)">
      <Real unit="W"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="motor_power_2" valueReference="138" causality="output" variability="continuous" initial="calculated" description="Electrical power of motor 2, voltage times current (powertrain = true; 0 otherwise)">
      <Real unit="W"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="motor_power_3" valueReference="139" causality="output" variability="continuous" initial="calculated" description="Electrical power of motor 3, voltage times current (powertrain = true; 0 otherwise)">
      <Real unit="W"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="motor_power_4" valueReference="140" causality="output" variability="continuous" initial="calculated" description="Electrical power of motor 4, voltage times current (powertrain = true; 0 otherwise)">
      <Real unit="W"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="battery_voltage" valueReference="141" causality="output" variability="continuous" initial="calculated" description="Battery terminal voltage (powertrain = true; 0 otherwise)">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="battery_current" valueReference="142" causality="output" variability="continuous" initial="calculated" description="Battery discharge current (powertrain = true; 0 otherwise)">
      <Real unit="A"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="battery_soc" valueReference="143" causality="output" variability="continuous" initial="calculated" description="Battery state of charge, 0 to 1 (powertrain = true; 0 otherwise)">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="energy_used" valueReference="144" causality="output" variability="continuous" initial="calculated" description="Energy drawn from the battery since initialization (powertrain = true; 0 otherwise)">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="mass" valueReference="200" causality="parameter" variability="fixed" initial="exact" description="Vehicle mass">
      <Real unit="kg" min="0.001" max="10000.0" start="7.711171"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="Ixx" valueReference="201" causality="parameter" variability="fixed" initial="exact" description="Principal moment of inertia about body x">
      <Real unit="kg.m2" min="1e-9" max="10000.0" start="0.077"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="Iyy" valueReference="202" causality="parameter" variability="fixed" initial="exact" description="Principal moment of inertia about body y">
      <Real unit="kg.m2" min="1e-9" max="10000.0" start="0.077"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="Izz" valueReference="203" causality="parameter" variability="fixed" initial="exact" description="Principal moment of inertia about body z">
      <Real unit="kg.m2" min="1e-9" max="10000.0" start="0.142"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="arm_length" valueReference="204" causality="parameter" variability="fixed" initial="exact" description="Distance from the centre of mass to each rotor axis">
      <Real unit="m" min="0.001" max="10.0" start="0.3"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="layout" valueReference="264" causality="parameter" variability="fixed" initial="exact" description="Rotor layout: 1 x (the paper&apos;s: rotor 1 front-right, 2 rear-right, 3 rear-left, 4 front-left), 2 + (rotor 1 front, 2 right, 3 rear, 4 left), each rotor arm_length from the centre of mass">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="rotor_height" valueReference="265" causality="parameter" variability="fixed" initial="exact" description="Height of the rotor planes above the centre of mass (the hubs at z = -rotor_height in body axes)">
      <Real unit="m" min="0.0" max="10.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="spin_mirrored" valueReference="266" causality="parameter" variability="fixed" initial="exact" description="Spin pattern: false the paper&apos;s (rotors 1 and 3 clockwise seen from above, 2 and 4 counter-clockwise), true mirrored (rotor 1 counter-clockwise)">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="rotor_inertia" valueReference="205" causality="parameter" variability="fixed" initial="exact" description="Spin inertia of one rotor with its motor bell">
      <Real unit="kg.m2" min="0.0" max="1.0" start="0.00035"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="motor_time_constant" valueReference="206" causality="parameter" variability="fixed" initial="exact" description="First-order motor lag time constant (0 = ideal motor)">
      <Real unit="s" min="0.0" max="10.0" start="0.03"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="omega_max" valueReference="207" causality="parameter" variability="fixed" initial="exact" description="Upper limit of rotor speed">
      <Real unit="rad/s" displayUnit="rpm" min="1.0" max="10000.0" start="1200.0"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="rho" valueReference="208" causality="parameter" variability="fixed" initial="exact" description="Air density">
      <Real unit="kg/m3" min="0.001" max="10.0" start="1.225"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="g" valueReference="209" causality="parameter" variability="fixed" initial="exact" description="Gravitational acceleration (along +z NED)">
      <Real unit="m/s2" min="0.0" max="100.0" start="9.80665"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="drag_area_x" valueReference="210" causality="parameter" variability="fixed" initial="exact" description="Fuselage drag area CD*A along body x">
      <Real unit="m2" min="0.0" max="100.0" start="0.5"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="drag_area_y" valueReference="211" causality="parameter" variability="fixed" initial="exact" description="Fuselage drag area CD*A along body y">
      <Real unit="m2" min="0.0" max="100.0" start="0.5"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="drag_area_z" valueReference="212" causality="parameter" variability="fixed" initial="exact" description="Fuselage drag area CD*A along body z">
      <Real unit="m2" min="0.0" max="100.0" start="0.5"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="rotor_model" valueReference="213" causality="parameter" variability="fixed" initial="exact" description="Rotor load model: 1 quadratic (T = k_thrust*Omega^2, Q = k_torque*Omega^2), 2 load map (interpolated in loadmap_file, C1 cubic), 3 blade-element model solved at every evaluation (slow)">
      <Integer min="1" max="3" start="2"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="six_component_loads" valueReference="214" causality="parameter" variability="fixed" initial="exact" description="Use all six rotor loads (true) or the paper&apos;s four: thrust, H-force, torque, rolling moment (false)">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="k_thrust" valueReference="215" causality="parameter" variability="fixed" initial="exact" description="Quadratic thrust coefficient (rotor_model = 1)">
      <Real unit="N.s2/rad2" min="1e-12" max="1.0" start="5.251441325496528e-5"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="k_torque" valueReference="216" causality="parameter" variability="fixed" initial="exact" description="Quadratic torque coefficient (rotor_model = 1)">
      <Real unit="N.m.s2/rad2" min="0.0" max="1.0" start="9.640108333333333e-7"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="loadmap_file" valueReference="217" causality="parameter" variability="fixed" initial="exact" description="Load-map file, relative to the FMU&apos;s resources directory (rotor_model = 2 and 3): binary (loadmap_15x4.bin, the default) or JSON (loadmap_15x4.json, the same map)">
      <String start="loadmap_15x4.bin"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="max_step" valueReference="218" causality="parameter" variability="fixed" initial="exact" description="Largest internal RK4 step; each communication step is split into equal sub-steps">
      <Real unit="s" min="1e-6" max="1.0" start="0.001"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="surface_effects" valueReference="232" causality="parameter" variability="fixed" initial="exact" description="Ground and ceiling effect on each rotor&apos;s thrust: 0 off, 1 Cheeseman-Bennett (1955) single rotor, 2 Sanchez-Cuevas et al. (2017) multirotor (neighbouring rotors and body); the ceiling effect applies in 1 and 2 when ceiling_present">
      <Integer min="0" max="2" start="0"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="rotor_radius" valueReference="233" causality="parameter" variability="fixed" initial="exact" description="Rotor radius R of the surface models (0.1905 m: 15 in propeller)">
      <Real unit="m" min="0.001" max="10.0" start="0.1905"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="ground_altitude" valueReference="234" causality="parameter" variability="fixed" initial="exact" description="Altitude (-z NED) of the ground plane">
      <Real unit="m" min="-10000.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="table_altitude" valueReference="235" causality="parameter" variability="fixed" initial="exact" description="Altitude (-z NED) of the table&apos;s top: a raised rectangle on the ground">
      <Real unit="m" min="-10000.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="table_x_min" valueReference="236" causality="parameter" variability="fixed" initial="exact" description="Table extent north, lower edge (no table when table_x_min &gt;= table_x_max)">
      <Real unit="m" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="table_x_max" valueReference="237" causality="parameter" variability="fixed" initial="exact" description="Table extent north, upper edge">
      <Real unit="m" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="table_y_min" valueReference="238" causality="parameter" variability="fixed" initial="exact" description="Table extent east, lower edge (no table when table_y_min &gt;= table_y_max)">
      <Real unit="m" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="table_y_max" valueReference="239" causality="parameter" variability="fixed" initial="exact" description="Table extent east, upper edge">
      <Real unit="m" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="ceiling_present" valueReference="240" causality="parameter" variability="fixed" initial="exact" description="Is there a ceiling at ceiling_altitude (its effect applies when surface_effects &gt; 0)?">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="ceiling_altitude" valueReference="241" causality="parameter" variability="fixed" initial="exact" description="Altitude (-z NED) of the ceiling">
      <Real unit="m" min="-10000.0" max="10000.0" start="100.0"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="ground_effect_kb" valueReference="242" causality="parameter" variability="fixed" initial="exact" description="Body coefficient K_b of the multirotor ground-effect model (surface_effects = 2)">
      <Real unit="1" min="0.0" max="100.0" start="2.0"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="ceiling_k1" valueReference="243" causality="parameter" variability="fixed" initial="exact" description="K1 of the ceiling model T_ICE/T_OCE = 1/(1 - (R/(z + K2))^2/K1)">
      <Real unit="1" min="0.001" max="1000.0" start="6.924"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="ceiling_k2" valueReference="244" causality="parameter" variability="fixed" initial="exact" description="K2 of the ceiling model (a length)">
      <Real unit="m" min="0.0" max="10.0" start="0.03782"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="ground_contact" valueReference="245" causality="parameter" variability="fixed" initial="exact" description="Model the landing gear&apos;s contact with the ground plane and the table top (four feet, spring-damper and friction)">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="gear_radius" valueReference="246" causality="parameter" variability="fixed" initial="exact" description="Horizontal distance of each foot from the centre (feet under the arms)">
      <Real unit="m" min="0.0" max="10.0" start="0.2"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="gear_depth" valueReference="247" causality="parameter" variability="fixed" initial="exact" description="Depth of the feet below the centre of mass along z_body">
      <Real unit="m" min="0.0" max="10.0" start="0.15"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="contact_stiffness" valueReference="248" causality="parameter" variability="fixed" initial="exact" description="Normal stiffness of each foot">
      <Real unit="N/m" min="0.0" max="100000000.0" start="10000.0"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="contact_damping" valueReference="249" causality="parameter" variability="fixed" initial="exact" description="Normal damping of each foot (the force is clipped at zero: no pull)">
      <Real unit="N.s/m" min="0.0" max="1000000.0" start="250.0"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="friction_coefficient" valueReference="250" causality="parameter" variability="fixed" initial="exact" description="Coulomb friction coefficient of the feet">
      <Real unit="1" min="0.0" max="10.0" start="0.5"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="friction_slip_speed" valueReference="251" causality="parameter" variability="fixed" initial="exact" description="Slip speed of the regularized Coulomb friction">
      <Real unit="m/s" min="1e-6" max="10.0" start="0.05"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="powertrain" valueReference="252" causality="parameter" variability="fixed" initial="exact" description="Model each rotor&apos;s brushless motor, its speed controller (PI on speed, duty cycle in [0, 1]) and the battery, the rotor speeds driven by the torque balance (true), or the first-order lag of motor_time_constant (false); with true, motor_time_constant is the speed controllers&apos; closed-loop time constant">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="motor_kt" valueReference="253" causality="parameter" variability="fixed" initial="exact" description="Motor torque constant Kt = back-EMF constant, 60/(2 pi Kv) for Kv in rpm/V (default: the T-Motor AT4130 KV300, Kv = 300 rpm/V)">
      <Real unit="N.m/A" min="1e-6" max="10.0" start="0.03183098861837907"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="motor_resistance" valueReference="254" causality="parameter" variability="fixed" initial="exact" description="Motor winding resistance, with the speed controller&apos;s">
      <Real unit="Ohm" min="1e-6" max="100.0" start="0.032"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="motor_no_load_current" valueReference="255" causality="parameter" variability="fixed" initial="exact" description="Motor no-load current I0: the shaft loses Kt*I0 to friction and iron losses">
      <Real unit="A" min="0.0" max="1000.0" start="1.8"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="battery_cells_series" valueReference="256" causality="parameter" variability="fixed" initial="exact" description="Battery cells in series">
      <Integer min="1" max="100" start="12"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="battery_cells_parallel" valueReference="257" causality="parameter" variability="fixed" initial="exact" description="Battery strings of cells in parallel">
      <Integer min="1" max="1000" start="1"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="battery_cell_capacity" valueReference="258" causality="parameter" variability="fixed" initial="exact" description="Capacity of one cell (1 mAh = 3.6 A.s)">
      <Real unit="A.s" min="0.001" max="10000000.0" start="21600.0"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="battery_cell_r0" valueReference="259" causality="parameter" variability="fixed" initial="exact" description="Series resistance of one cell">
      <Real unit="Ohm" min="0.0" max="10.0" start="0.00217"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="battery_cell_r1" valueReference="260" causality="parameter" variability="fixed" initial="exact" description="Resistance of one cell&apos;s RC pair (0: none)">
      <Real unit="Ohm" min="0.0" max="10.0" start="0.00136"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="battery_cell_c1" valueReference="261" causality="parameter" variability="fixed" initial="exact" description="Capacitance of one cell&apos;s RC pair">
      <Real unit="F" min="1e-6" max="1000000000.0" start="24200.0"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="battery_cell_cutoff" valueReference="262" causality="parameter" variability="fixed" initial="exact" description="Cut-off voltage per cell: the speed controllers draw no more power than holds the battery voltage at cells_series times this">
      <Real unit="V" min="0.0" max="5.0" start="3.0"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="battery_initial_soc" valueReference="263" causality="parameter" variability="fixed" initial="exact" description="State of charge at initialization">
      <Real unit="1" min="0.0" max="1.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="x0" valueReference="220" causality="parameter" variability="fixed" initial="exact" description="Initial position north (NED)">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="y0" valueReference="221" causality="parameter" variability="fixed" initial="exact" description="Initial position east (NED)">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="z0" valueReference="222" causality="parameter" variability="fixed" initial="exact" description="Initial position down (NED; -altitude)">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="u0" valueReference="223" causality="parameter" variability="fixed" initial="exact" description="Initial velocity along body x">
      <Real unit="m/s" min="-250.0" max="250.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="v0" valueReference="224" causality="parameter" variability="fixed" initial="exact" description="Initial velocity along body y">
      <Real unit="m/s" min="-250.0" max="250.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="w0" valueReference="225" causality="parameter" variability="fixed" initial="exact" description="Initial velocity along body z">
      <Real unit="m/s" min="-250.0" max="250.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="phi0" valueReference="226" causality="parameter" variability="fixed" initial="exact" description="Initial roll angle">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="theta0" valueReference="227" causality="parameter" variability="fixed" initial="exact" description="Initial pitch angle">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="psi0" valueReference="228" causality="parameter" variability="fixed" initial="exact" description="Initial yaw angle">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="p0" valueReference="229" causality="parameter" variability="fixed" initial="exact" description="Initial roll rate">
      <Real unit="rad/s" displayUnit="deg/s" min="-200.0" max="200.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="q0" valueReference="230" causality="parameter" variability="fixed" initial="exact" description="Initial pitch rate">
      <Real unit="rad/s" displayUnit="deg/s" min="-200.0" max="200.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="r0" valueReference="231" causality="parameter" variability="fixed" initial="exact" description="Initial yaw rate">
      <Real unit="rad/s" displayUnit="deg/s" min="-200.0" max="200.0" start="0.0"/>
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
      <Unknown index="40" dependencies=""/>
      <Unknown index="53" dependencies=""/>
      <Unknown index="54" dependencies=""/>
      <Unknown index="55" dependencies=""/>
      <Unknown index="56" dependencies=""/>
      <Unknown index="57" dependencies=""/>
      <Unknown index="58" dependencies=""/>
      <Unknown index="59" dependencies=""/>
      <Unknown index="60" dependencies=""/>
      <Unknown index="61" dependencies=""/>
      <Unknown index="62" dependencies=""/>
      <Unknown index="63" dependencies=""/>
      <Unknown index="64" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="2" dependencies="1 75"/>
      <Unknown index="3" dependencies="1 17 18 19 41 45 49 69 70 71 72 75 76 81 83 85 87 88 89 90 91 92 93 94 95 96 97 98 99 119 120 121 122 123 124 125 126 127 128 129 130"/>
      <Unknown index="4" dependencies="1 17 18 19 41 45 49 69 70 71 72 75 76 81 84 85 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 122 123 124 125 126 127 128 129 130"/>
      <Unknown index="6" dependencies="5 75"/>
      <Unknown index="7" dependencies="5 17 18 19 42 46 50 69 70 71 72 75 76 81 83 85 87 88 89 90 91 92 93 94 95 96 97 98 99 119 120 121 122 123 124 125 126 127 128 129 130"/>
      <Unknown index="8" dependencies="5 17 18 19 42 46 50 69 70 71 72 75 76 81 84 85 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 122 123 124 125 126 127 128 129 130"/>
      <Unknown index="10" dependencies="9 75"/>
      <Unknown index="11" dependencies="9 17 18 19 43 47 51 69 70 71 72 75 76 81 83 85 87 88 89 90 91 92 93 94 95 96 97 98 99 119 120 121 122 123 124 125 126 127 128 129 130"/>
      <Unknown index="12" dependencies="9 17 18 19 43 47 51 69 70 71 72 75 76 81 84 85 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 122 123 124 125 126 127 128 129 130"/>
      <Unknown index="14" dependencies="13 75"/>
      <Unknown index="15" dependencies="13 17 18 19 44 48 52 69 70 71 72 75 76 81 83 85 87 88 89 90 91 92 93 94 95 96 97 98 99 119 120 121 122 123 124 125 126 127 128 129 130"/>
      <Unknown index="16" dependencies="13 17 18 19 44 48 52 69 70 71 72 75 76 81 84 85 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 122 123 124 125 126 127 128 129 130"/>
      <Unknown index="20" dependencies="119"/>
      <Unknown index="21" dependencies="120"/>
      <Unknown index="22" dependencies="121"/>
      <Unknown index="23" dependencies="121"/>
      <Unknown index="24" dependencies="122"/>
      <Unknown index="25" dependencies="123"/>
      <Unknown index="26" dependencies="124"/>
      <Unknown index="27" dependencies="128"/>
      <Unknown index="28" dependencies="129"/>
      <Unknown index="29" dependencies="130"/>
      <Unknown index="30" dependencies="125 126 127"/>
      <Unknown index="31" dependencies="125 126 127"/>
      <Unknown index="32" dependencies="125 126 127"/>
      <Unknown index="33" dependencies="122 123 124 125 126 127"/>
      <Unknown index="34" dependencies="122 123 124 125 126 127"/>
      <Unknown index="35" dependencies="122 123 124 125 126 127"/>
      <Unknown index="36" dependencies="1 5 9 13 17 18 19 41 42 43 44 45 46 47 48 49 50 51 52 65 69 70 71 72 75 76 78 79 80 81 82 83 85 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 119 120 121 122 123 124 125 126 127 128 129 130"/>
      <Unknown index="37" dependencies="1 5 9 13 17 18 19 41 42 43 44 45 46 47 48 49 50 51 52 65 69 70 71 72 75 76 78 79 80 81 82 83 85 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 119 120 121 122 123 124 125 126 127 128 129 130"/>
      <Unknown index="38" dependencies="1 5 9 13 17 18 19 41 42 43 44 45 46 47 48 49 50 51 52 65 69 70 71 72 75 76 78 79 80 81 82 83 85 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 119 120 121 122 123 124 125 126 127 128 129 130"/>
      <Unknown index="39" dependencies="125 126 127"/>
      <Unknown index="40" dependencies="89 90 91 92 93 94 100 101 102 103 104 105 106 119 120 121 122 123 124 125 126 127 128 129 130"/>
      <Unknown index="53" dependencies="1 5 9 13 17 18 19 41 42 43 44 45 46 47 48 49 50 51 52 69 70 71 72 73 74 75 76 81 84 85 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 122 123 124 125 126 127 128 129 130"/>
      <Unknown index="54" dependencies="1 5 9 13 17 18 19 41 42 43 44 45 46 47 48 49 50 51 52 69 70 71 72 73 74 75 76 81 84 85 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 122 123 124 125 126 127 128 129 130"/>
      <Unknown index="55" dependencies="1 5 9 13 17 18 19 41 42 43 44 45 46 47 48 49 50 51 52 69 70 71 72 73 74 75 76 81 84 85 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 122 123 124 125 126 127 128 129 130"/>
      <Unknown index="56" dependencies="1 5 9 13 17 18 19 41 42 43 44 45 46 47 48 49 50 51 52 69 70 71 72 73 74 75 76 81 84 85 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 122 123 124 125 126 127 128 129 130"/>
      <Unknown index="57" dependencies="1 5 9 13 17 18 19 41 42 43 44 45 46 47 48 49 50 51 52 69 70 71 72 73 74 75 76 81 84 85 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 122 123 124 125 126 127 128 129 130"/>
      <Unknown index="58" dependencies="1 5 9 13 17 18 19 41 42 43 44 45 46 47 48 49 50 51 52 69 70 71 72 73 74 75 76 81 84 85 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 122 123 124 125 126 127 128 129 130"/>
      <Unknown index="59" dependencies="1 5 9 13 17 18 19 41 42 43 44 45 46 47 48 49 50 51 52 69 70 71 72 73 74 75 76 81 84 85 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 122 123 124 125 126 127 128 129 130"/>
      <Unknown index="60" dependencies="1 5 9 13 17 18 19 41 42 43 44 45 46 47 48 49 50 51 52 69 70 71 72 73 74 75 76 81 84 85 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 122 123 124 125 126 127 128 129 130"/>
      <Unknown index="61" dependencies="1 5 9 13 17 18 19 41 42 43 44 45 46 47 48 49 50 51 52 69 70 71 72 73 74 75 76 81 84 85 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 122 123 124 125 126 127 128 129 130"/>
      <Unknown index="62" dependencies="1 5 9 13 17 18 19 41 42 43 44 45 46 47 48 49 50 51 52 69 70 71 72 73 74 75 76 81 84 85 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 122 123 124 125 126 127 128 129 130"/>
      <Unknown index="63" dependencies="1 5 9 13 17 18 19 41 42 43 44 45 46 47 48 49 50 51 52 69 70 71 72 73 74 75 76 81 84 85 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 122 123 124 125 126 127 128 129 130"/>
      <Unknown index="64" dependencies="1 5 9 13 17 18 19 41 42 43 44 45 46 47 48 49 50 51 52 69 70 71 72 73 74 75 76 81 84 85 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 122 123 124 125 126 127 128 129 130"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
