<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="LongitudinalDynamics" guid="{83ae5b1e-9d5f-0c91-6f22-eb6058f48114}" description="Vehicle body with air drag, grade and rolling resistance, and axle loads with load transfer (Kučera &amp; Píštěk eq. 5)" author="powertrain-fmu contributors" version="0.1.0" generationTool="powertrain-fmu 0.1.0" license="MIT" generationDateAndTime="1970-01-01T00:00:00Z" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="LongitudinalDynamics" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
      <DisplayUnit name="%" factor="100"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="kN" factor="0.001"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
      <DisplayUnit name="t" factor="0.001"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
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
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
      <DisplayUnit name="g" factor="0.10197162129779283"/>
    </Unit>
    <Unit name="m2">
      <BaseUnit m="2"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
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
  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="mass" valueReference="0" description="Vehicle mass (including wheels)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" displayUnit="t" min="1" max="1000000" start="41000"/>
    </ScalarVariable>
    <ScalarVariable name="axles" valueReference="1" description="Number of axles (1-3)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="3" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="x_axle_2" valueReference="2" description="Axle 2 position behind the front axle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="50" start="3.7"/>
    </ScalarVariable>
    <ScalarVariable name="x_axle_3" valueReference="3" description="Axle 3 position behind the front axle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="50" start="5.15"/>
    </ScalarVariable>
    <ScalarVariable name="x_cg" valueReference="4" description="Centre of gravity behind the front axle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="50" start="2.9"/>
    </ScalarVariable>
    <ScalarVariable name="h_cg" valueReference="5" description="Centre of gravity height" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="10" start="1.4"/>
    </ScalarVariable>
    <ScalarVariable name="f_roll" valueReference="6" description="Rolling resistance coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="0.5" start="0.008"/>
    </ScalarVariable>
    <ScalarVariable name="cd_a" valueReference="7" description="Drag coefficient times frontal area" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" min="0" max="100" start="5.25"/>
    </ScalarVariable>
    <ScalarVariable name="rho_air" valueReference="8" description="Air density" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" min="0" max="10" start="1.2"/>
    </ScalarVariable>
    <ScalarVariable name="g" valueReference="9" description="Gravitational acceleration" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0" max="100" start="9.81"/>
    </ScalarVariable>
    <ScalarVariable name="v_start" valueReference="10" description="Initial vehicle speed" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" displayUnit="km/h" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_step" valueReference="11" description="Internal integration step; a communication step is cut into equal substeps no longer than this" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" displayUnit="ms" min="1e-7" max="1" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="Fx_total" valueReference="12" description="Sum of the longitudinal tire forces on the vehicle, positive forward" causality="input" variability="continuous">
      <Real unit="N" displayUnit="kN" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="slope" valueReference="13" description="Road slope angle, positive uphill" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="v" valueReference="14" description="Vehicle speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
    <ScalarVariable name="distance" valueReference="15" description="Distance travelled" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="a" valueReference="16" description="Vehicle acceleration at the current inputs" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="axle[1].Fz" valueReference="17" description="Vertical load of axle 1 (0 if the vehicle has fewer axles)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="axle[2].Fz" valueReference="18" description="Vertical load of axle 2 (0 if the vehicle has fewer axles)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="axle[3].Fz" valueReference="19" description="Vertical load of axle 3 (0 if the vehicle has fewer axles)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="15" dependencies=""/>
      <Unknown index="16" dependencies=""/>
      <Unknown index="17" dependencies="13 14"/>
      <Unknown index="18" dependencies="13 14"/>
      <Unknown index="19" dependencies="13 14"/>
      <Unknown index="20" dependencies="13 14"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="15"/>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
      <Unknown index="20"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
