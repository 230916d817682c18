<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Manoeuvre" guid="{74313a29-6437-5fe7-b97d-128e804a7a76}" description="Manoeuvre schedule: piecewise-linear references and inputs from a CSV schedule, named after the inputs of Autopilot.fmu and Quadrotor.fmu they drive" author="quadrotor-fmu developers" version="0.1.0" copyright="Copyright (c) 2026 the quadrotor-fmu developers" license="MIT License (documentation/LICENSE.txt)" generationTool="quadrotor-fmu 0.1.0" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="Manoeuvre" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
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
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Initialization, reset, FMU-state save and restore"/>
    <Category name="logStatusWarning" description="Values clamped to an envelope and other recoverable anomalies"/>
    <Category name="logStatusError" description="Failed calls: the function, the variable and the fault (always logged)"/>
    <Category name="logStatusFatal" description="Internal failures that make the instance unusable (always logged)"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="40.0" tolerance="1e-6" stepSize="0.001"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="u_ref" valueReference="1" causality="output" variability="continuous" initial="calculated" description="Autopilot.fmu: demanded forward velocity in the heading frame (mode 0)">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="v_ref" valueReference="2" causality="output" variability="continuous" initial="calculated" description="Autopilot.fmu: demanded rightward velocity in the heading frame (mode 0)">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="climb_rate_ref" valueReference="3" causality="output" variability="continuous" initial="calculated" description="Autopilot.fmu: demanded climb rate, up positive (both modes)">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="psi_ref" valueReference="4" causality="output" variability="continuous" initial="calculated" description="Autopilot.fmu: demanded azimuth (both modes)">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="phi_ref" valueReference="5" causality="output" variability="continuous" initial="calculated" description="Autopilot.fmu: demanded roll angle (mode 1)">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="theta_ref" valueReference="6" causality="output" variability="continuous" initial="calculated" description="Autopilot.fmu: demanded pitch angle (mode 1)">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="mode" valueReference="7" causality="output" variability="discrete" initial="calculated" description="Autopilot.fmu: flight mode, 0 velocity, 1 attitude (held from point to point)">
      <Integer min="0" max="1"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="omega_cmd_1" valueReference="8" causality="output" variability="continuous" initial="calculated" description="Quadrotor.fmu: commanded speed of rotor 1">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="omega_cmd_2" valueReference="9" causality="output" variability="continuous" initial="calculated" description="Quadrotor.fmu: commanded speed of rotor 2">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="omega_cmd_3" valueReference="10" causality="output" variability="continuous" initial="calculated" description="Quadrotor.fmu: commanded speed of rotor 3">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="omega_cmd_4" valueReference="11" causality="output" variability="continuous" initial="calculated" description="Quadrotor.fmu: commanded speed of rotor 4">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="wind_n" valueReference="12" causality="output" variability="continuous" initial="calculated" description="Quadrotor.fmu: wind velocity, north component (NED: where the air moves to)">
      <Real unit="m/s" min="-250.0" max="250.0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="wind_e" valueReference="13" causality="output" variability="continuous" initial="calculated" description="Quadrotor.fmu: wind velocity, east component">
      <Real unit="m/s" min="-250.0" max="250.0"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="wind_d" valueReference="14" causality="output" variability="continuous" initial="calculated" description="Quadrotor.fmu: wind velocity, down component">
      <Real unit="m/s" min="-250.0" max="250.0"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="schedule_file" valueReference="100" causality="parameter" variability="fixed" initial="exact" description="Schedule CSV (signal,time,value; see the documentation): relative to the FMU&apos;s resources directory, or an absolute path">
      <String start="schedule.csv"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="1" dependencies=""/>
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
      <Unknown index="14" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="1" dependencies="15"/>
      <Unknown index="2" dependencies="15"/>
      <Unknown index="3" dependencies="15"/>
      <Unknown index="4" dependencies="15"/>
      <Unknown index="5" dependencies="15"/>
      <Unknown index="6" dependencies="15"/>
      <Unknown index="7" dependencies="15"/>
      <Unknown index="8" dependencies="15"/>
      <Unknown index="9" dependencies="15"/>
      <Unknown index="10" dependencies="15"/>
      <Unknown index="11" dependencies="15"/>
      <Unknown index="12" dependencies="15"/>
      <Unknown index="13" dependencies="15"/>
      <Unknown index="14" dependencies="15"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
