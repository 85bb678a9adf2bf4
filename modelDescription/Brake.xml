<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Brake" guid="{eccbefd0-a433-a133-4f6f-f4d11e58c2d9}" description="Disc brake on a wheel inertia: T_b = mu·F·R_m·N against the rotation, holding at standstill (Kučera &amp; Píštěk §2.7)" author="powertrain-fmu contributors" version="0.1.0" generationTool="powertrain-fmu 0.1.0" license="MIT" generationDateAndTime="1970-01-01T00:00:00Z" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Brake" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <ScalarVariable name="J" valueReference="0" description="Inertia of the braked wheel (wheel, tire and brake disc)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-6" max="10000" start="14"/>
    </ScalarVariable>
    <ScalarVariable name="w_start" valueReference="1" description="Initial wheel speed" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="-100000" max="100000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="phi_start" valueReference="2" description="Initial wheel angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="mu" valueReference="3" description="Pad friction coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="2" start="0.4"/>
    </ScalarVariable>
    <ScalarVariable name="R_m" valueReference="4" description="Mean friction radius" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.001" max="2" start="0.18"/>
    </ScalarVariable>
    <ScalarVariable name="surfaces" valueReference="5" description="Number of friction surfaces N" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="20" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="F_max" valueReference="6" description="Clamp force at full demand" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" displayUnit="kN" min="0" max="10000000" start="70000"/>
    </ScalarVariable>
    <ScalarVariable name="internal_step" valueReference="7" description="Internal integration step; a communication step is cut into equal substeps no longer than this" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" displayUnit="ms" min="1e-7" max="1" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="T_drive" valueReference="8" description="Net torque driving the wheel (drive minus road load), positive forward" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="demand" valueReference="9" description="Brake demand 0..1: clamp force = demand·F_max" causality="input" variability="continuous">
      <Real unit="1" displayUnit="%" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="w" valueReference="10" description="Wheel speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="phi" valueReference="11" description="Wheel angle" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="T_b" valueReference="12" description="Brake torque acting on the wheel at the current inputs, positive against forward rotation" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="11" dependencies=""/>
      <Unknown index="12" dependencies=""/>
      <Unknown index="13" dependencies="9 10"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
