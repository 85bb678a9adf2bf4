<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Tire" guid="{be2b2133-e33e-d0a2-7253-70a449ec2ae1}" description="Wheel with a PAC2002 Magic Formula tire (pure longitudinal, transient slip) against a vehicle speed input, with drive and brake torques (Kučera &amp; Píštěk §2.8)" author="powertrain-fmu contributors" version="0.1.0" generationTool="powertrain-fmu 0.1.0" license="MIT" generationDateAndTime="1970-01-01T00:00:00Z" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Tire" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
      <DisplayUnit name="%" factor="100"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="kN" factor="0.001"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
      <DisplayUnit name="kN.m" factor="0.001"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000"/>
      <DisplayUnit name="km" factor="0.001"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="km/h" factor="3.6"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="rpm" factor="9.549296585513721"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000"/>
      <DisplayUnit name="h" factor="0.0002777777777777778"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Model events with their time: gear engaged or neutral, clutch lock and break-away, brake hold, control phases, engine stall and start"/>
    <Category name="logStatusWarning" description="Calls that return fmi2Warning"/>
    <Category name="logStatusDiscard" description="Calls that return fmi2Discard"/>
    <Category name="logStatusError" description="Calls that return fmi2Error"/>
    <Category name="logStatusFatal" description="Calls that return fmi2Fatal"/>
    <Category name="logAll" description="Every call with its arguments (only once fmi2SetDebugLogging enables it or all categories)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="J" valueReference="0" description="Inertia of wheel, tire and brake disc" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-6" max="10000" start="14"/>
    </ScalarVariable>
    <ScalarVariable name="r_e" valueReference="1" description="Effective rolling radius" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.05" max="3" start="0.52"/>
    </ScalarVariable>
    <ScalarVariable name="w_start" valueReference="2" description="Initial wheel speed" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="-100000" max="100000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="phi_start" valueReference="3" description="Initial wheel angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_step" valueReference="4" description="Internal integration step; a communication step is cut into equal substeps no longer than this" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" displayUnit="ms" min="1e-7" max="1" start="0.00004"/>
    </ScalarVariable>
    <ScalarVariable name="tir_file" valueReference="5" description="Tire property file (.tir, PAC2002) in the FMU&apos;s resources" causality="parameter" variability="fixed" initial="exact">
      <String start="315_80R22.5_pac2002.tir"/>
    </ScalarVariable>
    <ScalarVariable name="T_drive" valueReference="6" description="Torque driving the wheel, positive forward" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="T_brake" valueReference="7" description="Brake torque magnitude (&gt;= 0), acting against the rotation" causality="input" variability="continuous">
      <Real unit="N.m" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="Fz" valueReference="8" description="Vertical load on the tire" causality="input" variability="continuous">
      <Real unit="N" displayUnit="kN" start="35000"/>
    </ScalarVariable>
    <ScalarVariable name="vx" valueReference="9" description="Vehicle (wheel centre) speed, positive forward" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="km/h" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="w" valueReference="10" description="Wheel speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="phi" valueReference="11" description="Wheel angle" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="Fx" valueReference="12" description="Longitudinal tire force on the vehicle, positive forward, at the current inputs" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="slip" valueReference="13" description="Transient longitudinal slip kappa&apos; = u/sigma_kappa, positive when driving" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="11" dependencies=""/>
      <Unknown index="12" dependencies=""/>
      <Unknown index="13" dependencies="9 10"/>
      <Unknown index="14" dependencies="9"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
