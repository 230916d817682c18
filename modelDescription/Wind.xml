<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Wind" guid="{1e1c8b79-ac95-5e76-865b-234cadfb2e53}" description="Wind: steady wind with log-law shear, a 1-cosine gust and seeded Dryden turbulence (MIL-F-8785C low altitude), named after Quadrotor.fmu&apos;s wind inputs" author="quadrotor-fmu developers" version="0.1.0" copyright="Copyright (c) 2026 the quadrotor-fmu developers" license="MIT License (documentation/LICENSE.txt)" generationTool="quadrotor-fmu 0.1.0" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="Wind" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Initialization, reset, FMU-state save and restore"/>
    <Category name="logStatusWarning" description="Values clamped to an envelope and other recoverable anomalies"/>
    <Category name="logStatusError" description="Failed calls: the function, the variable and the fault (always logged)"/>
    <Category name="logStatusFatal" description="Internal failures that make the instance unusable (always logged)"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="20.0" tolerance="1e-6" stepSize="0.001"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="altitude" valueReference="1" causality="input" variability="continuous" description="Altitude h = -z of the vehicle (Quadrotor.fmu&apos;s output of that name): the height of the shear profile and of the turbulence scales">
      <Real unit="m" min="-1000000.0" max="1000000.0" start="50.0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="wind_n" valueReference="100" causality="output" variability="continuous" initial="calculated" description="Wind velocity, north component (NED: where the air moves to): the sum of the components">
      <Real unit="m/s" min="-250.0" max="250.0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="wind_e" valueReference="101" causality="output" variability="continuous" initial="calculated" description="Wind velocity, east component (NED)">
      <Real unit="m/s" min="-250.0" max="250.0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="wind_d" valueReference="102" causality="output" variability="continuous" initial="calculated" description="Wind velocity, down component (NED)">
      <Real unit="m/s" min="-250.0" max="250.0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="mean_wind_speed" valueReference="103" causality="output" variability="continuous" initial="calculated" description="Steady wind speed at the altitude (with the shear profile when wind_shear is on; 0 when steady_wind is off)">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="gust_speed" valueReference="104" causality="output" variability="continuous" initial="calculated" description="Speed of the 1-cosine discrete gust (0 when gust is off)">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="turbulence_u" valueReference="105" causality="output" variability="continuous" initial="calculated" description="Dryden turbulence along the mean wind&apos;s direction (horizontal; 0 when turbulence is off)">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="turbulence_v" valueReference="106" causality="output" variability="continuous" initial="calculated" description="Dryden turbulence across the mean wind, horizontal, 90 deg to its right">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="turbulence_w" valueReference="107" causality="output" variability="continuous" initial="calculated" description="Dryden turbulence, vertical (positive down)">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="sigma_u" valueReference="108" causality="output" variability="continuous" initial="calculated" description="Turbulence intensity sigma_u = sigma_v at the altitude (0 when turbulence is off)">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="sigma_w" valueReference="109" causality="output" variability="continuous" initial="calculated" description="Turbulence intensity sigma_w = 0.1 W20 (0 when turbulence is off)">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="length_u" valueReference="110" causality="output" variability="continuous" initial="calculated" description="Turbulence scale length L_u = L_v at the altitude">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="length_w" valueReference="111" causality="output" variability="continuous" initial="calculated" description="Turbulence scale length L_w = h at the altitude">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="steady_wind" valueReference="200" causality="parameter" variability="fixed" initial="exact" description="Switch: the steady wind of wind_speed from wind_direction">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="wind_speed" valueReference="201" causality="parameter" variability="fixed" initial="exact" description="Steady wind speed (at reference_height when wind_shear is on)">
      <Real unit="m/s" min="0.0" max="100.0" start="7.716666666666667"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="wind_direction" valueReference="202" causality="parameter" variability="fixed" initial="exact" description="Direction the steady wind blows FROM, clockwise from north (meteorological: 0 = a north wind, blowing south); also the axis of turbulence_u">
      <Real unit="rad" displayUnit="deg" min="-10.0" max="10.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="reference_height" valueReference="203" causality="parameter" variability="fixed" initial="exact" description="Height at which wind_speed holds when wind_shear is on (MIL-F-8785C: 20 ft = 6.096 m)">
      <Real unit="m" min="0.9144000000000001" max="304.8" start="6.096"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="wind_shear" valueReference="204" causality="parameter" variability="fixed" initial="exact" description="Switch: the steady wind follows the log law U(h) = wind_speed ln(h/z0)/ln(reference_height/z0) (MIL-F-8785C; h clamped to [3, 1000] ft)">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="roughness_length" valueReference="205" causality="parameter" variability="fixed" initial="exact" description="Surface roughness length z0 of the log law, below 3 ft (MIL-F-8785C: 0.15 ft = 0.04572 m for Category C flight phases, 2 ft otherwise)">
      <Real unit="m" min="1e-5" max="0.9" start="0.045720000000000004"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="gust" valueReference="206" causality="parameter" variability="fixed" initial="exact" description="Switch: the 1-cosine discrete gust (MIL-F-8785C)">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="gust_amplitude" valueReference="207" causality="parameter" variability="fixed" initial="exact" description="Gust amplitude v_m (its peak speed)">
      <Real unit="m/s" min="0.0" max="100.0" start="3.0"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="gust_length" valueReference="208" causality="parameter" variability="fixed" initial="exact" description="Gust length d_m: distance from the gust&apos;s start to its peak; it is over after 2 d_m, crossed at airspeed">
      <Real unit="m" min="0.001" max="100000.0" start="20.0"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="gust_start" valueReference="209" causality="parameter" variability="fixed" initial="exact" description="Time at which the gust starts">
      <Real unit="s" min="-1000000000.0" max="1000000000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="gust_direction" valueReference="210" causality="parameter" variability="fixed" initial="exact" description="Direction the gust blows FROM, clockwise from north (as wind_direction)">
      <Real unit="rad" displayUnit="deg" min="-10.0" max="10.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="gust_elevation" valueReference="211" causality="parameter" variability="fixed" initial="exact" description="Angle below the horizontal of the direction the gust blows to (pi/2: a downdraft, -pi/2: an updraft)">
      <Real unit="rad" displayUnit="deg" min="-1.5707963267948966" max="1.5707963267948966" start="0.0"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="turbulence" valueReference="212" causality="parameter" variability="fixed" initial="exact" description="Switch: Dryden turbulence, low-altitude form (MIL-F-8785C; altitude clamped to [10, 1000] ft)">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="turbulence_w20" valueReference="213" causality="parameter" variability="fixed" initial="exact" description="Turbulence intensity as the wind speed W20 at 20 ft: sigma_w = 0.1 W20 (15 kt = 7.72 m/s light, 30 kt = 15.43 m/s moderate, 45 kt = 23.15 m/s severe)">
      <Real unit="m/s" min="0.0" max="50.0" start="7.716666666666667"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="airspeed" valueReference="214" causality="parameter" variability="fixed" initial="exact" description="Speed V of the vehicle relative to the air mass: turns the turbulence&apos;s and the gust&apos;s lengths into times (Taylor&apos;s frozen turbulence); for a hover in a mean wind, that wind&apos;s speed">
      <Real unit="m/s" min="0.1" max="300.0" start="10.0"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="seed" valueReference="215" causality="parameter" variability="fixed" initial="exact" description="Seed of the turbulence&apos;s white noise (xoshiro256** seeded by splitmix64): the same seed gives the same turbulence in every importer">
      <Integer start="1"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="internal_step" valueReference="216" causality="parameter" variability="fixed" initial="exact" description="Sample time of the wind: the outputs are the wind at the last grid point t0 + k*internal_step at or before the communication point (any communication step is taken, the remainder carried)">
      <Real unit="s" min="1e-6" max="1.0" start="0.001"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="2" dependencies=""/>
      <Unknown index="3" dependencies=""/>
      <Unknown index="4" dependencies=""/>
      <Unknown index="5" dependencies=""/>
      <Unknown index="6" dependencies=""/>
      <Unknown index="7" dependencies=""/>
      <Unknown index="8" dependencies=""/>
      <Unknown index="9" dependencies=""/>
      <Unknown index="10" dependencies=""/>
      <Unknown index="11" dependencies=""/>
      <Unknown index="12" dependencies=""/>
      <Unknown index="13" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="2" dependencies="1 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
      <Unknown index="3" dependencies="1 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
      <Unknown index="4" dependencies="1 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
      <Unknown index="5" dependencies="1 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
      <Unknown index="6" dependencies="1 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
      <Unknown index="7" dependencies="1 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
      <Unknown index="8" dependencies="1 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
      <Unknown index="9" dependencies="1 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
      <Unknown index="10" dependencies="1 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
      <Unknown index="11" dependencies="1 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
      <Unknown index="12" dependencies="1 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
      <Unknown index="13" dependencies="1 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
