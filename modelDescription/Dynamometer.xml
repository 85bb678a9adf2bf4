<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Dynamometer" guid="{a6850cbb-476f-bc05-2d78-655fadb84f97}" description="Engine test bed: holds the Engine block at a speed set-point (PI load torque) or loads it, and measures torque and power" author="powertrain-fmu contributors" version="0.1.0" generationTool="powertrain-fmu 0.1.0" license="MIT" generationDateAndTime="1970-01-01T00:00:00Z" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Dynamometer" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
      <DisplayUnit name="%" factor="100"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
      <DisplayUnit name="kN.m" factor="0.001"/>
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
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
  <DefaultExperiment startTime="0" stopTime="2" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="J" valueReference="0" description="Inertia of the crank mechanism and flywheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.0001" max="10000" start="3.5"/>
    </ScalarVariable>
    <ScalarVariable name="idle_speed" valueReference="1" description="Idle speed held by the idle governor" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="1" max="2000" start="68.06784082777885"/>
    </ScalarVariable>
    <ScalarVariable name="max_speed" valueReference="2" description="Governed maximum speed: full fuel available up to here" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="1" max="5000" start="219.9114857512855"/>
    </ScalarVariable>
    <ScalarVariable name="cut_speed" valueReference="3" description="Fuel cut speed: the governor droops the fuel linearly to zero at this speed" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="1" max="5000" start="230.3834612632515"/>
    </ScalarVariable>
    <ScalarVariable name="b" valueReference="4" description="Additional viscous friction (the default curves are net torques already)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="idle_gain" valueReference="5" description="Idle governor gain K: fuel fraction added per relative speed deficit below idle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1000" start="20"/>
    </ScalarVariable>
    <ScalarVariable name="w_start" valueReference="6" description="Initial crank speed" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="-10000" max="10000" start="68.06784082777885"/>
    </ScalarVariable>
    <ScalarVariable name="phi_start" valueReference="7" description="Initial crank angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="table.speed[1]" valueReference="8" description="Speed of an engine-curve table point (shared by the full-load and motoring curves; strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0" max="5000" start="62.83185307179586"/>
    </ScalarVariable>
    <ScalarVariable name="table.speed[2]" valueReference="9" description="Speed of an engine-curve table point (shared by the full-load and motoring curves; strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0" max="5000" start="83.7758040957278"/>
    </ScalarVariable>
    <ScalarVariable name="table.speed[3]" valueReference="10" description="Speed of an engine-curve table point (shared by the full-load and motoring curves; strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0" max="5000" start="104.71975511965977"/>
    </ScalarVariable>
    <ScalarVariable name="table.speed[4]" valueReference="11" description="Speed of an engine-curve table point (shared by the full-load and motoring curves; strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0" max="5000" start="115.19173063162575"/>
    </ScalarVariable>
    <ScalarVariable name="table.speed[5]" valueReference="12" description="Speed of an engine-curve table point (shared by the full-load and motoring curves; strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0" max="5000" start="136.1356816555577"/>
    </ScalarVariable>
    <ScalarVariable name="table.speed[6]" valueReference="13" description="Speed of an engine-curve table point (shared by the full-load and motoring curves; strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0" max="5000" start="157.07963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="table.speed[7]" valueReference="14" description="Speed of an engine-curve table point (shared by the full-load and motoring curves; strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0" max="5000" start="188.49555921538757"/>
    </ScalarVariable>
    <ScalarVariable name="table.speed[8]" valueReference="15" description="Speed of an engine-curve table point (shared by the full-load and motoring curves; strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0" max="5000" start="209.43951023931953"/>
    </ScalarVariable>
    <ScalarVariable name="table.speed[9]" valueReference="16" description="Speed of an engine-curve table point (shared by the full-load and motoring curves; strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0" max="5000" start="219.9114857512855"/>
    </ScalarVariable>
    <ScalarVariable name="full_load.torque[1]" valueReference="17" description="Full-fuel torque T_max at the table speed of the same index" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-100000" max="100000" start="1300"/>
    </ScalarVariable>
    <ScalarVariable name="full_load.torque[2]" valueReference="18" description="Full-fuel torque T_max at the table speed of the same index" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-100000" max="100000" start="1750"/>
    </ScalarVariable>
    <ScalarVariable name="full_load.torque[3]" valueReference="19" description="Full-fuel torque T_max at the table speed of the same index" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-100000" max="100000" start="2050"/>
    </ScalarVariable>
    <ScalarVariable name="full_load.torque[4]" valueReference="20" description="Full-fuel torque T_max at the table speed of the same index" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-100000" max="100000" start="2100"/>
    </ScalarVariable>
    <ScalarVariable name="full_load.torque[5]" valueReference="21" description="Full-fuel torque T_max at the table speed of the same index" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-100000" max="100000" start="2080"/>
    </ScalarVariable>
    <ScalarVariable name="full_load.torque[6]" valueReference="22" description="Full-fuel torque T_max at the table speed of the same index" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-100000" max="100000" start="1950"/>
    </ScalarVariable>
    <ScalarVariable name="full_load.torque[7]" valueReference="23" description="Full-fuel torque T_max at the table speed of the same index" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-100000" max="100000" start="1724"/>
    </ScalarVariable>
    <ScalarVariable name="full_load.torque[8]" valueReference="24" description="Full-fuel torque T_max at the table speed of the same index" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-100000" max="100000" start="1450"/>
    </ScalarVariable>
    <ScalarVariable name="full_load.torque[9]" valueReference="25" description="Full-fuel torque T_max at the table speed of the same index" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-100000" max="100000" start="1250"/>
    </ScalarVariable>
    <ScalarVariable name="motoring.torque[1]" valueReference="26" description="Zero-fuel (motoring) torque T_min at the table speed of the same index" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-100000" max="100000" start="-80"/>
    </ScalarVariable>
    <ScalarVariable name="motoring.torque[2]" valueReference="27" description="Zero-fuel (motoring) torque T_min at the table speed of the same index" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-100000" max="100000" start="-98.66666666666667"/>
    </ScalarVariable>
    <ScalarVariable name="motoring.torque[3]" valueReference="28" description="Zero-fuel (motoring) torque T_min at the table speed of the same index" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-100000" max="100000" start="-117.33333333333334"/>
    </ScalarVariable>
    <ScalarVariable name="motoring.torque[4]" valueReference="29" description="Zero-fuel (motoring) torque T_min at the table speed of the same index" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-100000" max="100000" start="-126.66666666666666"/>
    </ScalarVariable>
    <ScalarVariable name="motoring.torque[5]" valueReference="30" description="Zero-fuel (motoring) torque T_min at the table speed of the same index" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-100000" max="100000" start="-145.33333333333331"/>
    </ScalarVariable>
    <ScalarVariable name="motoring.torque[6]" valueReference="31" description="Zero-fuel (motoring) torque T_min at the table speed of the same index" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-100000" max="100000" start="-164"/>
    </ScalarVariable>
    <ScalarVariable name="motoring.torque[7]" valueReference="32" description="Zero-fuel (motoring) torque T_min at the table speed of the same index" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-100000" max="100000" start="-192"/>
    </ScalarVariable>
    <ScalarVariable name="motoring.torque[8]" valueReference="33" description="Zero-fuel (motoring) torque T_min at the table speed of the same index" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-100000" max="100000" start="-210.66666666666666"/>
    </ScalarVariable>
    <ScalarVariable name="motoring.torque[9]" valueReference="34" description="Zero-fuel (motoring) torque T_min at the table speed of the same index" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-100000" max="100000" start="-220"/>
    </ScalarVariable>
    <ScalarVariable name="bandwidth" valueReference="35" description="Closed-loop bandwidth w_c of the PI speed controller" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.001" max="10000" start="20"/>
    </ScalarVariable>
    <ScalarVariable name="damping_ratio" valueReference="36" description="Damping ratio of the speed control loop" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.05" max="10" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="window_cycles" valueReference="37" description="Measurement window in working cycles (720 deg each for a four-stroke engine)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1" max="100000" start="10"/>
    </ScalarVariable>
    <ScalarVariable name="max_torque" valueReference="38" description="Torque capacity of the dynamometer (limits the controller, anti-windup)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="1" max="10000000" start="20000"/>
    </ScalarVariable>
    <ScalarVariable name="internal_step" valueReference="39" description="Internal integration step; a communication step is cut into equal substeps no longer than this" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" displayUnit="ms" min="1e-7" max="1" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="mode" valueReference="40" description="0: hold the speed set-point w_set; 1: apply the load torque T_set" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="u" valueReference="41" description="Engine throttle 0..1" causality="input" variability="continuous">
      <Real unit="1" displayUnit="%" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="w_set" valueReference="42" description="Speed set-point (speed mode)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="rpm" start="115.19173063162575"/>
    </ScalarVariable>
    <ScalarVariable name="T_set" valueReference="43" description="Load torque (load mode)" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="w" valueReference="44" description="Engine flange speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="T_load" valueReference="45" description="Load torque the dynamometer applies now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="T_mean" valueReference="46" description="Cycle-mean torque (work per crank angle) over the last measurement window" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="P_mean" valueReference="47" description="Mean power T_load·w over the last measurement window" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <ScalarVariable name="w_mean" valueReference="48" description="Mean speed over the last measurement window" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="P" valueReference="49" description="Power absorbed now, T_load·w" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="45" dependencies=""/>
      <Unknown index="46" dependencies=""/>
      <Unknown index="47" dependencies=""/>
      <Unknown index="48" dependencies=""/>
      <Unknown index="49" dependencies=""/>
      <Unknown index="50" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
