<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Differential" guid="{d1e12834-9741-70b3-64a2-45f5ff9b8641}" description="Differential (or transfer case with asymmetric split) with a lock: pinion and two side shafts (Kučera &amp; Píštěk eqs. 3-4)" author="powertrain-fmu contributors" version="0.1.0" generationTool="powertrain-fmu 0.1.0" license="MIT" generationDateAndTime="1970-01-01T00:00:00Z" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Differential" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
      <DisplayUnit name="%" factor="100"/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
      <DisplayUnit name="kJ" factor="0.001"/>
      <DisplayUnit name="MJ" factor="1e-6"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
      <DisplayUnit name="kN.m" factor="0.001"/>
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
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="ratio" valueReference="0" description="Ratio i of pinion speed to carrier speed" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.05" max="50" start="4.7"/>
    </ScalarVariable>
    <ScalarVariable name="efficiency" valueReference="1" description="Mesh efficiency; losses oppose the power flow" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.5" max="1" start="0.96"/>
    </ScalarVariable>
    <ScalarVariable name="split" valueReference="2" description="Share s of the carrier torque sent to the left output (0.5 = open differential)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.01" max="0.99" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="J_in" valueReference="3" description="Inertia of the input pinion" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-9" max="1000000" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="J_l" valueReference="4" description="Inertia of the left side shaft gear" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-9" max="1000000" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="J_r" valueReference="5" description="Inertia of the right side shaft gear" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-9" max="1000000" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="lock_torque" valueReference="6" description="Torque capacity of the closed lock between the two sides" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" max="100000000" start="50000"/>
    </ScalarVariable>
    <ScalarVariable name="w_start" valueReference="7" description="Initial speed of both side shafts (the pinion starts at ratio times this)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="-100000" max="100000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_step" valueReference="8" description="Internal integration step; a communication step is cut into equal substeps no longer than this" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" displayUnit="ms" min="1e-7" max="1" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="T_in" valueReference="9" description="Torque driving the input pinion" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="T_l" valueReference="10" description="Load torque resisting at the left output" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="T_r" valueReference="11" description="Load torque resisting at the right output" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="lock" valueReference="12" description="Lock 0 (open) .. 1 (closed): fraction of lock_torque coupling the two sides" causality="input" variability="continuous">
      <Real unit="1" displayUnit="%" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="w_in" valueReference="13" description="Speed of the input pinion" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="phi_in" valueReference="14" description="Angle of the input pinion" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="w_l" valueReference="15" description="Speed of the left output" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="phi_l" valueReference="16" description="Angle of the left output" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="w_r" valueReference="17" description="Speed of the right output" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="phi_r" valueReference="18" description="Angle of the right output" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="T_left" valueReference="19" description="Torque the differential (mesh and lock) transmits to the left output, at the end of the last step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="T_right" valueReference="20" description="Torque the differential (mesh and lock) transmits to the right output, at the end of the last step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="E_loss" valueReference="21" description="Energy lost in the mesh (its efficiency) and the lock since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" displayUnit="kJ"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="14" dependencies=""/>
      <Unknown index="15" dependencies=""/>
      <Unknown index="16" dependencies=""/>
      <Unknown index="17" dependencies=""/>
      <Unknown index="18" dependencies=""/>
      <Unknown index="19" dependencies=""/>
      <Unknown index="20" dependencies=""/>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
