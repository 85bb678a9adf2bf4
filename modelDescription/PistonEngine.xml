<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="PistonEngine" guid="{7947379d-6117-b725-e8a9-e2878fac462d}" description="V8 diesel from per-cylinder 720° torque, crank stiffness, torsional damper and flywheel (Kučera &amp; Píštěk §2.3)" author="powertrain-fmu contributors" version="0.1.0" generationTool="powertrain-fmu 0.1.0" license="MIT" generationDateAndTime="1970-01-01T00:00:00Z" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="PistonEngine" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <Unit name="N.m/rad">
      <BaseUnit kg="1" m="2" s="-2" rad="-1"/>
      <DisplayUnit name="kN.m/rad" factor="0.001"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="bar" factor="0.00001"/>
    </Unit>
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
      <DisplayUnit name="kW" factor="0.001"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
      <DisplayUnit name="t" factor="0.001"/>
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
    <ScalarVariable name="bore" valueReference="0" description="Cylinder bore" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.01" max="1" start="0.12"/>
    </ScalarVariable>
    <ScalarVariable name="stroke" valueReference="1" description="Piston stroke (twice the crank radius)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.01" max="2" start="0.14"/>
    </ScalarVariable>
    <ScalarVariable name="rod" valueReference="2" description="Connecting-rod length (centre to centre)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.01" max="5" start="0.24"/>
    </ScalarVariable>
    <ScalarVariable name="compression_ratio" valueReference="3" description="Geometric compression ratio" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="2" max="40" start="17"/>
    </ScalarVariable>
    <ScalarVariable name="p_intake" valueReference="4" description="Intake (boost) pressure, absolute; the exhaust stroke is at the same pressure" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="10000" max="10000000" start="220000"/>
    </ScalarVariable>
    <ScalarVariable name="p_crankcase" valueReference="5" description="Crankcase pressure under the piston" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0" max="1000000" start="100000"/>
    </ScalarVariable>
    <ScalarVariable name="n_poly" valueReference="6" description="Polytropic exponent of compression and expansion" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1" max="1.7" start="1.35"/>
    </ScalarVariable>
    <ScalarVariable name="soc" valueReference="7" description="Start of combustion relative to firing TDC (negative: before TDC)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1.0471975511965976" max="1.0471975511965976" start="-0.06981317007977318"/>
    </ScalarVariable>
    <ScalarVariable name="burn_duration" valueReference="8" description="Combustion duration of the Wiebe heat release" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.017453292519943295" max="3.141592653589793" start="0.9599310885968813"/>
    </ScalarVariable>
    <ScalarVariable name="wiebe_a" valueReference="9" description="Wiebe efficiency parameter a" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.1" max="20" start="6.908"/>
    </ScalarVariable>
    <ScalarVariable name="wiebe_m" valueReference="10" description="Wiebe shape factor m" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="10" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="m_osc" valueReference="11" description="Oscillating mass per cylinder (piston, pin, rings, small end of the rod)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" max="1000" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="fuel_filter_time" valueReference="12" description="Time constant of the low-pass filter on the speed the fuel metering and governors see" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" displayUnit="ms" min="0.0001" max="10" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="J_throw" valueReference="13" description="Inertia of each crank throw with the rotating part of its rods" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.00001" max="1000" start="0.15"/>
    </ScalarVariable>
    <ScalarVariable name="J_damper" valueReference="14" description="Torsional damper ring inertia" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.00001" max="1000" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="J_flywheel" valueReference="15" description="Flywheel inertia" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.00001" max="10000" start="2.6"/>
    </ScalarVariable>
    <ScalarVariable name="c_crank" valueReference="16" description="Torsional stiffness of each crank section between throws" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="1" max="10000000000" start="1500000"/>
    </ScalarVariable>
    <ScalarVariable name="k_crank" valueReference="17" description="Damping of each crank section" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" max="1000000" start="5"/>
    </ScalarVariable>
    <ScalarVariable name="c_flywheel" valueReference="18" description="Torsional stiffness from the last throw to the flywheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="1" max="10000000000" start="2000000"/>
    </ScalarVariable>
    <ScalarVariable name="k_flywheel" valueReference="19" description="Damping from the last throw to the flywheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" max="1000000" start="5"/>
    </ScalarVariable>
    <ScalarVariable name="c_damper" valueReference="20" description="Stiffness of the torsional damper&apos;s elastic element" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="1" max="10000000000" start="400000"/>
    </ScalarVariable>
    <ScalarVariable name="k_damper" valueReference="21" description="Damping of the torsional damper" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" max="1000000" start="100"/>
    </ScalarVariable>
    <ScalarVariable name="w_start" valueReference="22" description="Initial speed of every body" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="-10000" max="10000" start="68.06784082777885"/>
    </ScalarVariable>
    <ScalarVariable name="internal_step" valueReference="23" description="Internal step (keep it below about 1 deg of crank angle at the highest speed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" displayUnit="ms" min="1e-7" max="0.01" start="0.00005"/>
    </ScalarVariable>
    <ScalarVariable name="idle_speed" valueReference="24" description="Idle speed held by the idle governor" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="1" max="2000" start="68.06784082777885"/>
    </ScalarVariable>
    <ScalarVariable name="max_speed" valueReference="25" description="Governed maximum speed: full fuel available up to here" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="1" max="5000" start="219.9114857512855"/>
    </ScalarVariable>
    <ScalarVariable name="cut_speed" valueReference="26" description="Fuel cut speed: the governor droops the fuel linearly to zero at this speed" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="1" max="5000" start="230.3834612632515"/>
    </ScalarVariable>
    <ScalarVariable name="b" valueReference="27" description="Additional viscous friction (the default curves are net torques already)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="idle_gain" valueReference="28" description="Idle governor gain K: fuel fraction added per relative speed deficit below idle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1000" start="20"/>
    </ScalarVariable>
    <ScalarVariable name="table.speed[1]" valueReference="29" description="Speed of an engine-curve table point (shared by the full-load and motoring curves; strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0" max="5000" start="62.83185307179586"/>
    </ScalarVariable>
    <ScalarVariable name="table.speed[2]" valueReference="30" description="Speed of an engine-curve table point (shared by the full-load and motoring curves; strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0" max="5000" start="83.7758040957278"/>
    </ScalarVariable>
    <ScalarVariable name="table.speed[3]" valueReference="31" description="Speed of an engine-curve table point (shared by the full-load and motoring curves; strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0" max="5000" start="104.71975511965977"/>
    </ScalarVariable>
    <ScalarVariable name="table.speed[4]" valueReference="32" description="Speed of an engine-curve table point (shared by the full-load and motoring curves; strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0" max="5000" start="115.19173063162575"/>
    </ScalarVariable>
    <ScalarVariable name="table.speed[5]" valueReference="33" description="Speed of an engine-curve table point (shared by the full-load and motoring curves; strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0" max="5000" start="136.1356816555577"/>
    </ScalarVariable>
    <ScalarVariable name="table.speed[6]" valueReference="34" description="Speed of an engine-curve table point (shared by the full-load and motoring curves; strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0" max="5000" start="157.07963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="table.speed[7]" valueReference="35" description="Speed of an engine-curve table point (shared by the full-load and motoring curves; strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0" max="5000" start="188.49555921538757"/>
    </ScalarVariable>
    <ScalarVariable name="table.speed[8]" valueReference="36" description="Speed of an engine-curve table point (shared by the full-load and motoring curves; strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0" max="5000" start="209.43951023931953"/>
    </ScalarVariable>
    <ScalarVariable name="table.speed[9]" valueReference="37" description="Speed of an engine-curve table point (shared by the full-load and motoring curves; strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0" max="5000" start="219.9114857512855"/>
    </ScalarVariable>
    <ScalarVariable name="full_load.torque[1]" valueReference="38" description="Full-fuel torque T_max at the table speed of the same index" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-100000" max="100000" start="1300"/>
    </ScalarVariable>
    <ScalarVariable name="full_load.torque[2]" valueReference="39" description="Full-fuel torque T_max at the table speed of the same index" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-100000" max="100000" start="1750"/>
    </ScalarVariable>
    <ScalarVariable name="full_load.torque[3]" valueReference="40" description="Full-fuel torque T_max at the table speed of the same index" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-100000" max="100000" start="2050"/>
    </ScalarVariable>
    <ScalarVariable name="full_load.torque[4]" valueReference="41" description="Full-fuel torque T_max at the table speed of the same index" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-100000" max="100000" start="2100"/>
    </ScalarVariable>
    <ScalarVariable name="full_load.torque[5]" valueReference="42" description="Full-fuel torque T_max at the table speed of the same index" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-100000" max="100000" start="2080"/>
    </ScalarVariable>
    <ScalarVariable name="full_load.torque[6]" valueReference="43" description="Full-fuel torque T_max at the table speed of the same index" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-100000" max="100000" start="1950"/>
    </ScalarVariable>
    <ScalarVariable name="full_load.torque[7]" valueReference="44" description="Full-fuel torque T_max at the table speed of the same index" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-100000" max="100000" start="1724"/>
    </ScalarVariable>
    <ScalarVariable name="full_load.torque[8]" valueReference="45" description="Full-fuel torque T_max at the table speed of the same index" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-100000" max="100000" start="1450"/>
    </ScalarVariable>
    <ScalarVariable name="full_load.torque[9]" valueReference="46" description="Full-fuel torque T_max at the table speed of the same index" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-100000" max="100000" start="1250"/>
    </ScalarVariable>
    <ScalarVariable name="motoring.torque[1]" valueReference="47" description="Zero-fuel (motoring) torque T_min at the table speed of the same index" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-100000" max="100000" start="-80"/>
    </ScalarVariable>
    <ScalarVariable name="motoring.torque[2]" valueReference="48" description="Zero-fuel (motoring) torque T_min at the table speed of the same index" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-100000" max="100000" start="-98.66666666666667"/>
    </ScalarVariable>
    <ScalarVariable name="motoring.torque[3]" valueReference="49" description="Zero-fuel (motoring) torque T_min at the table speed of the same index" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-100000" max="100000" start="-117.33333333333334"/>
    </ScalarVariable>
    <ScalarVariable name="motoring.torque[4]" valueReference="50" description="Zero-fuel (motoring) torque T_min at the table speed of the same index" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-100000" max="100000" start="-126.66666666666666"/>
    </ScalarVariable>
    <ScalarVariable name="motoring.torque[5]" valueReference="51" description="Zero-fuel (motoring) torque T_min at the table speed of the same index" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-100000" max="100000" start="-145.33333333333331"/>
    </ScalarVariable>
    <ScalarVariable name="motoring.torque[6]" valueReference="52" description="Zero-fuel (motoring) torque T_min at the table speed of the same index" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-100000" max="100000" start="-164"/>
    </ScalarVariable>
    <ScalarVariable name="motoring.torque[7]" valueReference="53" description="Zero-fuel (motoring) torque T_min at the table speed of the same index" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-100000" max="100000" start="-192"/>
    </ScalarVariable>
    <ScalarVariable name="motoring.torque[8]" valueReference="54" description="Zero-fuel (motoring) torque T_min at the table speed of the same index" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-100000" max="100000" start="-210.66666666666666"/>
    </ScalarVariable>
    <ScalarVariable name="motoring.torque[9]" valueReference="55" description="Zero-fuel (motoring) torque T_min at the table speed of the same index" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-100000" max="100000" start="-220"/>
    </ScalarVariable>
    <ScalarVariable name="u" valueReference="56" description="Throttle (fuel demand) 0..1" causality="input" variability="continuous">
      <Real unit="1" displayUnit="%" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="T_out" valueReference="57" description="Load torque at the flywheel" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="w" valueReference="58" description="Flywheel speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="phi" valueReference="59" description="Flywheel angle" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="T" valueReference="60" description="Crank torque into the flywheel (last crank section)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="T_cyl" valueReference="61" description="Sum of the cylinder torques" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="P" valueReference="62" description="Power into the flywheel T·w" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <ScalarVariable name="w_stall" valueReference="63" description="A running engine that has run faster stalls below this speed" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0" max="1000" start="31.41592653589793"/>
    </ScalarVariable>
    <ScalarVariable name="w_fire" valueReference="64" description="A cranked engine fires at this speed" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0.001" max="1000" start="15.707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="T_starter" valueReference="65" description="Starter torque at standstill" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" max="100000" start="2000"/>
    </ScalarVariable>
    <ScalarVariable name="w_starter" valueReference="66" description="Starter no-load speed (its torque falls linearly to zero there)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0.001" max="1000" start="26.17993877991494"/>
    </ScalarVariable>
    <ScalarVariable name="start" valueReference="67" description="Starter: 1 cranks a stopped engine (from 0.5), 0 releases it" causality="input" variability="continuous">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="running" valueReference="68" description="1 while the engine runs, 0 when stopped" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="59" dependencies=""/>
      <Unknown index="60" dependencies=""/>
      <Unknown index="61" dependencies=""/>
      <Unknown index="62" dependencies=""/>
      <Unknown index="63" dependencies=""/>
      <Unknown index="69" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="69"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
