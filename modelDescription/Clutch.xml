<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Clutch" guid="{d115fd7f-4948-eb30-a327-6af16f8cf98c}" description="Dry friction clutch with Karnopp stick-slip between two side inertias (Kučera &amp; Píštěk §2.4)" author="powertrain-fmu contributors" version="0.1.0" generationTool="powertrain-fmu 0.1.0" license="MIT" generationDateAndTime="1970-01-01T00:00:00Z" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Clutch" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <ScalarVariable name="r_o" valueReference="0" description="Outer radius of the friction lining" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.001" max="2" start="0.215"/>
    </ScalarVariable>
    <ScalarVariable name="r_i" valueReference="1" description="Inner radius of the friction lining (&lt; r_o)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0" max="2" start="0.125"/>
    </ScalarVariable>
    <ScalarVariable name="surfaces" valueReference="2" description="Number of friction surfaces N" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="40" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="mu_k" valueReference="3" description="Kinetic friction coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="2" start="0.27"/>
    </ScalarVariable>
    <ScalarVariable name="mu_s" valueReference="4" description="Static friction coefficient (&gt;= mu_k)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="2" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="F_max" valueReference="5" description="Clamp force at full engagement" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" displayUnit="kN" min="0" max="10000000" start="22000"/>
    </ScalarVariable>
    <ScalarVariable name="uniform_pressure" valueReference="6" description="Effective radius: 0 = uniform wear (r_o+r_i)/2, 1 = uniform pressure" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="J_1" valueReference="7" description="Inertia of the driving side (pressure plate)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-9" max="1000000" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="J_2" valueReference="8" description="Inertia of the driven side (disc and input shaft)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-9" max="1000000" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="w_1_start" valueReference="9" description="Initial speed of side 1 (driving side)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="-100000" max="100000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="w_2_start" valueReference="10" description="Initial speed of side 2 (driven side)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="-100000" max="100000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_step" valueReference="11" description="Internal integration step; a communication step is cut into equal substeps no longer than this" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" displayUnit="ms" min="1e-7" max="1" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="T_in" valueReference="12" description="Torque driving side 1 (flywheel side)" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="T_out" valueReference="13" description="Load torque resisting side 2 (disc side)" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="engagement" valueReference="14" description="Engagement 0 (open) .. 1 (closed): clamp force = engagement·F_max" causality="input" variability="continuous">
      <Real unit="1" displayUnit="%" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="w_1" valueReference="15" description="Speed of side 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="phi_1" valueReference="16" description="Angle of side 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="w_2" valueReference="17" description="Speed of side 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="phi_2" valueReference="18" description="Angle of side 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="T_c" valueReference="19" description="Torque the clutch transmits (loads side 1, drives side 2) at the current inputs" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="slip" valueReference="20" description="Slip speed w_1 - w_2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="stuck" valueReference="21" description="true while the two sides are locked together (Karnopp stick)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="16" dependencies=""/>
      <Unknown index="17" dependencies=""/>
      <Unknown index="18" dependencies=""/>
      <Unknown index="19" dependencies=""/>
      <Unknown index="20" dependencies="13 14 15"/>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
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
