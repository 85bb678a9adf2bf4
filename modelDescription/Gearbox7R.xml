<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Gearbox7R" guid="{0972c358-76f2-e631-963a-47a858038258}" description="Transmission with 7 forward gears and reverse with a normal and a reduced range (14 forward ratios): input and output shafts joined by the engaged gear mesh (Kučera &amp; Píštěk §2.5)" author="powertrain-fmu contributors" version="0.1.0" generationTool="powertrain-fmu 0.1.0" license="MIT" generationDateAndTime="1970-01-01T00:00:00Z" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Gearbox7R" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <ScalarVariable name="ratio_1" valueReference="0" description="Ratio of gear 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.05" max="50" start="7.53"/>
    </ScalarVariable>
    <ScalarVariable name="ratio_2" valueReference="1" description="Ratio of gear 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.05" max="50" start="5.38"/>
    </ScalarVariable>
    <ScalarVariable name="ratio_3" valueReference="2" description="Ratio of gear 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.05" max="50" start="3.84"/>
    </ScalarVariable>
    <ScalarVariable name="ratio_4" valueReference="3" description="Ratio of gear 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.05" max="50" start="2.74"/>
    </ScalarVariable>
    <ScalarVariable name="ratio_5" valueReference="4" description="Ratio of gear 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.05" max="50" start="1.96"/>
    </ScalarVariable>
    <ScalarVariable name="ratio_6" valueReference="5" description="Ratio of gear 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.05" max="50" start="1.4"/>
    </ScalarVariable>
    <ScalarVariable name="ratio_7" valueReference="6" description="Ratio of gear 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.05" max="50" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="ratio_R" valueReference="7" description="Ratio of reverse (magnitude)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.05" max="50" start="7"/>
    </ScalarVariable>
    <ScalarVariable name="range_normal" valueReference="8" description="Ratio of the normal range" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.05" max="50" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="range_reduced" valueReference="9" description="Ratio of the reduced range" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.05" max="50" start="1.7"/>
    </ScalarVariable>
    <ScalarVariable name="efficiency" valueReference="10" description="Mesh efficiency; losses oppose the power flow in driving and overrun" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.5" max="1" start="0.97"/>
    </ScalarVariable>
    <ScalarVariable name="J_in" valueReference="11" description="Inertia of the input shaft with its gears" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-9" max="1000000" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="J_out" valueReference="12" description="Inertia of the output shaft with its gears" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-9" max="1000000" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="w_out_start" valueReference="13" description="Initial speed of the output shaft" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="-100000" max="100000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="w_in_start" valueReference="14" description="Initial speed of the input shaft when the box starts in neutral (in gear it starts at ratio·w_out_start)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="-100000" max="100000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_step" valueReference="15" description="Internal integration step; a communication step is cut into equal substeps no longer than this" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" displayUnit="ms" min="1e-7" max="1" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="T_in" valueReference="16" description="Torque driving the input shaft" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="T_out" valueReference="17" description="Load torque resisting at the output shaft" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="gear" valueReference="18" description="Selected gear: -1 reverse, 0 neutral, 1..n forward" causality="input" variability="discrete">
      <Integer min="-1" max="7" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="range" valueReference="19" description="Selected range: 0 normal, 1 reduced" causality="input" variability="discrete">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="w_in" valueReference="20" description="Speed of the input shaft" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="phi_in" valueReference="21" description="Angle of the input shaft" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="w_out" valueReference="22" description="Speed of the output shaft" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="phi_out" valueReference="23" description="Angle of the output shaft" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="gear_engaged" valueReference="24" description="Engaged gear: -1 reverse, 0 neutral, 1..n forward" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="ratio_engaged" valueReference="25" description="Engaged total ratio w_in/w_out (negative in reverse, 0 in neutral)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="E_loss" valueReference="26" description="Energy lost in the mesh (its efficiency) and at gear engagements since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" displayUnit="kJ"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
