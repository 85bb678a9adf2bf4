<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Retarder" guid="{4338557c-79c7-f81c-185f-63279e24a1fe}" description="Hydrodynamic retarder on a shaft: T_r = fill·min(k·w², T_max, P_max/|w|) against the rotation" author="powertrain-fmu contributors" version="0.1.0" generationTool="powertrain-fmu 0.1.0" license="MIT" generationDateAndTime="1970-01-01T00:00:00Z" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Retarder" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
      <DisplayUnit name="%" factor="100"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
      <DisplayUnit name="kN.m" factor="0.001"/>
    </Unit>
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
      <DisplayUnit name="kW" factor="0.001"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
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
  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="J" valueReference="0" description="Inertia of the rotor and the shaft it brakes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-6" max="10000" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="T_max" valueReference="1" description="Maximum braking torque (control valve limit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" max="1000000" start="3000"/>
    </ScalarVariable>
    <ScalarVariable name="w_T_max" valueReference="2" description="Shaft speed at which the full retarder&apos;s k·w² reaches T_max (k = T_max/w_T_max²)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0.001" max="100000" start="150"/>
    </ScalarVariable>
    <ScalarVariable name="P_max" valueReference="3" description="Maximum braking power (cooling limit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="W" displayUnit="kW" min="0" max="100000000" start="500000"/>
    </ScalarVariable>
    <ScalarVariable name="w_start" valueReference="4" description="Initial shaft speed" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="-100000" max="100000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="phi_start" valueReference="5" description="Initial shaft angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_step" valueReference="6" description="Internal integration step; a communication step is cut into equal substeps no longer than this" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" displayUnit="ms" min="1e-7" max="1" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="T_drive" valueReference="7" description="Net torque driving the shaft, positive forward" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fill" valueReference="8" description="Fill level 0 (empty) .. 1 (full)" causality="input" variability="continuous">
      <Real unit="1" displayUnit="%" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="w" valueReference="9" description="Shaft speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="phi" valueReference="10" description="Shaft angle" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="T_r" valueReference="11" description="Braking torque, positive against forward rotation" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="P" valueReference="12" description="Braking power (heat into the oil)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="10" dependencies=""/>
      <Unknown index="11" dependencies=""/>
      <Unknown index="12" dependencies="9"/>
      <Unknown index="13" dependencies="9"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
