<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="vehicle4x2" guid="{9cd1353d-9660-29f3-cd33-876d901f5102}" description="18 t 4x2 truck: engine, clutch, 5F+R gearbox, rear axle differential, four braked wheels, built-in start/shift/brake control" author="powertrain-fmu contributors" version="0.1.0" generationTool="powertrain-fmu 0.1.0" license="MIT" generationDateAndTime="1970-01-01T00:00:00Z" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="vehicle4x2" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="kN" factor="0.001"/>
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
  <DefaultExperiment startTime="0" stopTime="60" stepSize="0.02"/>
  <ModelVariables>
    <ScalarVariable name="clutch.r_o" valueReference="0" description="Outer radius of the friction lining" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.001" max="2" start="0.215"/>
    </ScalarVariable>
    <ScalarVariable name="clutch.r_i" valueReference="1" description="Inner radius of the friction lining (&lt; r_o)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0" max="2" start="0.125"/>
    </ScalarVariable>
    <ScalarVariable name="clutch.surfaces" valueReference="2" description="Number of friction surfaces N" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="40" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="clutch.mu_k" valueReference="3" description="Kinetic friction coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="2" start="0.27"/>
    </ScalarVariable>
    <ScalarVariable name="clutch.mu_s" valueReference="4" description="Static friction coefficient (&gt;= mu_k)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="2" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="clutch.F_max" valueReference="5" description="Clamp force at full engagement" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" displayUnit="kN" min="0" max="10000000" start="30000"/>
    </ScalarVariable>
    <ScalarVariable name="clutch.uniform_pressure" valueReference="6" description="Effective radius: 0 = uniform wear (r_o+r_i)/2, 1 = uniform pressure" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="clutch.J_1" valueReference="7" description="Inertia of the driving side (pressure plate)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-9" max="1000000" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="clutch.J_2" valueReference="8" description="Inertia of the driven side (disc and input shaft)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-9" max="1000000" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="control.start_delay" valueReference="9" description="Time standing still (clutch open, lowest gear) before moving off" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="1000000" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="control.launch_time" valueReference="10" description="Clutch closing time when moving off" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="1000" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="control.launch_throttle" valueReference="11" description="Throttle while the clutch closes at moving off" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" displayUnit="%" min="0" max="1" start="0.6"/>
    </ScalarVariable>
    <ScalarVariable name="control.drive_throttle" valueReference="12" description="Throttle while driving between shifts" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" displayUnit="%" min="0" max="1" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="control.upshift_speed" valueReference="13" description="Engine speed at which the next gear is selected" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0" max="10000" start="188.49555921538757"/>
    </ScalarVariable>
    <ScalarVariable name="control.shift_open_time" valueReference="14" description="Clutch opening time at a shift, from the torque reversal (in neutral)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="100" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="control.shift_change_time" valueReference="15" description="Gear change time (neutral, clutch open)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="100" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="control.shift_close_time" valueReference="16" description="Clutch closing time after a shift (then the drive throttle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="100" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="control.brake_engine_speed" valueReference="17" description="Engine speed in top gear at which the run ends by braking" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0" max="10000" start="198.96753472735355"/>
    </ScalarVariable>
    <ScalarVariable name="control.brake_vehicle_speed" valueReference="18" description="Vehicle speed in top gear at which the run ends by braking" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" displayUnit="km/h" min="0" max="1000" start="23.61111111111111"/>
    </ScalarVariable>
    <ScalarVariable name="control.brake_clutch_open_time" valueReference="19" description="Clutch opening time when the braking starts" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="100" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="control.brake_ramp_time" valueReference="20" description="Time over which the brake rises to its level" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="100" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="control.brake_level" valueReference="21" description="Brake demand (fraction of the maximum clamp force) when stopping and holding, and standing before the launch (hill hold)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" displayUnit="%" min="0" max="1" start="0.6"/>
    </ScalarVariable>
    <ScalarVariable name="control.n_gears" valueReference="22" description="Number of forward gears used (an integer): shifts go 1, 2, ..., n_gears" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="32" start="5"/>
    </ScalarVariable>
    <ScalarVariable name="control.standstill_speed" valueReference="23" description="Vehicle speed below which the vehicle counts as stopped (then the brakes hold)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" displayUnit="km/h" min="0" max="10" start="0.005"/>
    </ScalarVariable>
    <ScalarVariable name="control.stop_release_speed" valueReference="24" description="Speed below which the brake demand eases off towards stop_brake_level for a stop without a jerk (0: no easing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" displayUnit="km/h" min="0" max="100" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="control.stop_brake_level" valueReference="25" description="Brake demand at the moment of standstill when easing off" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" displayUnit="%" min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="control.throttle_rise_time" valueReference="26" description="Time the throttle takes to rise from 0 to 1 after the launch and after each shift (a pedal, not a step, which would excite the driveline&apos;s shuffle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="100" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="control.upshift_pull_time" valueReference="27" description="Time the clutch must have been locked at the drive throttle before an upshift" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="1000" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="control.lock_slip_speed" valueReference="28" description="Clutch slip speed up to which the clutch counts as locked" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0" max="1000" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="control.shift_unload_time" valueReference="29" description="Time the throttle takes to fall from 1 to 0 at the start of a shift, the clutch kept closed; the gear comes out (then the clutch opens) once the clutch torque has reversed, at the latest this time after the throttle reached 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="100" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="control.launch_hold_speed" valueReference="30" description="Engine speed below which the clutch closes more slowly when moving off, and stops closing at launch_open_speed (0: the clutch closes on schedule whatever the engine does)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0" max="10000" start="62.83185307179586"/>
    </ScalarVariable>
    <ScalarVariable name="control.launch_open_speed" valueReference="31" description="Engine speed below which the clutch opens again when moving off, ten times as fast as it closes on schedule from 100 rpm below (the driver keeps the engine from stalling)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0" max="10000" start="52.35987755982988"/>
    </ScalarVariable>
    <ScalarVariable name="diff_rear.ratio" valueReference="32" description="Ratio i of pinion speed to carrier speed" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.05" max="50" start="4.7"/>
    </ScalarVariable>
    <ScalarVariable name="diff_rear.efficiency" valueReference="33" description="Mesh efficiency; losses oppose the power flow" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.5" max="1" start="0.96"/>
    </ScalarVariable>
    <ScalarVariable name="diff_rear.split" valueReference="34" description="Share s of the carrier torque sent to the left output (0.5 = open differential)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.01" max="0.99" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="diff_rear.J_in" valueReference="35" description="Inertia of the input pinion" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-9" max="1000000" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="diff_rear.J_l" valueReference="36" description="Inertia of the left side shaft gear" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-9" max="1000000" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="diff_rear.J_r" valueReference="37" description="Inertia of the right side shaft gear" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-9" max="1000000" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="diff_rear.lock_torque" valueReference="38" description="Torque capacity of the closed lock between the two sides" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" max="100000000" start="50000"/>
    </ScalarVariable>
    <ScalarVariable name="engine.J" valueReference="39" description="Inertia of the crank mechanism and flywheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.0001" max="10000" start="3.5"/>
    </ScalarVariable>
    <ScalarVariable name="engine.idle_speed" valueReference="40" description="Idle speed held by the idle governor" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="1" max="2000" start="68.06784082777885"/>
    </ScalarVariable>
    <ScalarVariable name="engine.max_speed" valueReference="41" description="Governed maximum speed: full fuel available up to here" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="1" max="5000" start="219.9114857512855"/>
    </ScalarVariable>
    <ScalarVariable name="engine.cut_speed" valueReference="42" description="Fuel cut speed: the governor droops the fuel linearly to zero at this speed" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="1" max="5000" start="230.3834612632515"/>
    </ScalarVariable>
    <ScalarVariable name="engine.b" valueReference="43" description="Additional viscous friction (the default curves are net torques already)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="engine.idle_gain" valueReference="44" description="Idle governor gain K: fuel fraction added per relative speed deficit below idle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1000" start="20"/>
    </ScalarVariable>
    <ScalarVariable name="engine.w_start" valueReference="45" description="Initial crank speed" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="-10000" max="10000" start="68.06784082777885"/>
    </ScalarVariable>
    <ScalarVariable name="engine.table.speed[1]" valueReference="46" description="Speed of an engine-curve table point (shared by the full-load and motoring curves; strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0" max="5000" start="62.83185307179586"/>
    </ScalarVariable>
    <ScalarVariable name="engine.table.speed[2]" valueReference="47" description="Speed of an engine-curve table point (shared by the full-load and motoring curves; strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0" max="5000" start="83.7758040957278"/>
    </ScalarVariable>
    <ScalarVariable name="engine.table.speed[3]" valueReference="48" description="Speed of an engine-curve table point (shared by the full-load and motoring curves; strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0" max="5000" start="104.71975511965977"/>
    </ScalarVariable>
    <ScalarVariable name="engine.table.speed[4]" valueReference="49" description="Speed of an engine-curve table point (shared by the full-load and motoring curves; strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0" max="5000" start="115.19173063162575"/>
    </ScalarVariable>
    <ScalarVariable name="engine.table.speed[5]" valueReference="50" description="Speed of an engine-curve table point (shared by the full-load and motoring curves; strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0" max="5000" start="136.1356816555577"/>
    </ScalarVariable>
    <ScalarVariable name="engine.table.speed[6]" valueReference="51" description="Speed of an engine-curve table point (shared by the full-load and motoring curves; strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0" max="5000" start="157.07963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="engine.table.speed[7]" valueReference="52" description="Speed of an engine-curve table point (shared by the full-load and motoring curves; strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0" max="5000" start="188.49555921538757"/>
    </ScalarVariable>
    <ScalarVariable name="engine.table.speed[8]" valueReference="53" description="Speed of an engine-curve table point (shared by the full-load and motoring curves; strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0" max="5000" start="209.43951023931953"/>
    </ScalarVariable>
    <ScalarVariable name="engine.table.speed[9]" valueReference="54" description="Speed of an engine-curve table point (shared by the full-load and motoring curves; strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0" max="5000" start="219.9114857512855"/>
    </ScalarVariable>
    <ScalarVariable name="engine.full_load.torque[1]" valueReference="55" description="Full-fuel torque T_max at the table speed of the same index" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-100000" max="100000" start="1300"/>
    </ScalarVariable>
    <ScalarVariable name="engine.full_load.torque[2]" valueReference="56" description="Full-fuel torque T_max at the table speed of the same index" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-100000" max="100000" start="1750"/>
    </ScalarVariable>
    <ScalarVariable name="engine.full_load.torque[3]" valueReference="57" description="Full-fuel torque T_max at the table speed of the same index" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-100000" max="100000" start="2050"/>
    </ScalarVariable>
    <ScalarVariable name="engine.full_load.torque[4]" valueReference="58" description="Full-fuel torque T_max at the table speed of the same index" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-100000" max="100000" start="2100"/>
    </ScalarVariable>
    <ScalarVariable name="engine.full_load.torque[5]" valueReference="59" description="Full-fuel torque T_max at the table speed of the same index" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-100000" max="100000" start="2080"/>
    </ScalarVariable>
    <ScalarVariable name="engine.full_load.torque[6]" valueReference="60" description="Full-fuel torque T_max at the table speed of the same index" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-100000" max="100000" start="1950"/>
    </ScalarVariable>
    <ScalarVariable name="engine.full_load.torque[7]" valueReference="61" description="Full-fuel torque T_max at the table speed of the same index" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-100000" max="100000" start="1724"/>
    </ScalarVariable>
    <ScalarVariable name="engine.full_load.torque[8]" valueReference="62" description="Full-fuel torque T_max at the table speed of the same index" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-100000" max="100000" start="1450"/>
    </ScalarVariable>
    <ScalarVariable name="engine.full_load.torque[9]" valueReference="63" description="Full-fuel torque T_max at the table speed of the same index" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-100000" max="100000" start="1250"/>
    </ScalarVariable>
    <ScalarVariable name="engine.motoring.torque[1]" valueReference="64" description="Zero-fuel (motoring) torque T_min at the table speed of the same index" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-100000" max="100000" start="-80"/>
    </ScalarVariable>
    <ScalarVariable name="engine.motoring.torque[2]" valueReference="65" description="Zero-fuel (motoring) torque T_min at the table speed of the same index" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-100000" max="100000" start="-98.66666666666667"/>
    </ScalarVariable>
    <ScalarVariable name="engine.motoring.torque[3]" valueReference="66" description="Zero-fuel (motoring) torque T_min at the table speed of the same index" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-100000" max="100000" start="-117.33333333333334"/>
    </ScalarVariable>
    <ScalarVariable name="engine.motoring.torque[4]" valueReference="67" description="Zero-fuel (motoring) torque T_min at the table speed of the same index" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-100000" max="100000" start="-126.66666666666666"/>
    </ScalarVariable>
    <ScalarVariable name="engine.motoring.torque[5]" valueReference="68" description="Zero-fuel (motoring) torque T_min at the table speed of the same index" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-100000" max="100000" start="-145.33333333333331"/>
    </ScalarVariable>
    <ScalarVariable name="engine.motoring.torque[6]" valueReference="69" description="Zero-fuel (motoring) torque T_min at the table speed of the same index" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-100000" max="100000" start="-164"/>
    </ScalarVariable>
    <ScalarVariable name="engine.motoring.torque[7]" valueReference="70" description="Zero-fuel (motoring) torque T_min at the table speed of the same index" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-100000" max="100000" start="-192"/>
    </ScalarVariable>
    <ScalarVariable name="engine.motoring.torque[8]" valueReference="71" description="Zero-fuel (motoring) torque T_min at the table speed of the same index" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-100000" max="100000" start="-210.66666666666666"/>
    </ScalarVariable>
    <ScalarVariable name="engine.motoring.torque[9]" valueReference="72" description="Zero-fuel (motoring) torque T_min at the table speed of the same index" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-100000" max="100000" start="-220"/>
    </ScalarVariable>
    <ScalarVariable name="engine.w_stall" valueReference="73" description="A running engine that has run faster stalls below this speed" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0" max="1000" start="31.41592653589793"/>
    </ScalarVariable>
    <ScalarVariable name="engine.w_fire" valueReference="74" description="A cranked engine fires at this speed" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0.001" max="1000" start="15.707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="engine.T_drag" valueReference="75" description="Friction and compression torque of the stopped engine (static and kinetic)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" max="100000" start="150"/>
    </ScalarVariable>
    <ScalarVariable name="engine.T_starter" valueReference="76" description="Starter torque at standstill" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" max="100000" start="500"/>
    </ScalarVariable>
    <ScalarVariable name="engine.w_starter" valueReference="77" description="Starter no-load speed (its torque falls linearly to zero there)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0.001" max="1000" start="26.17993877991494"/>
    </ScalarVariable>
    <ScalarVariable name="engine.overspeed_factor" valueReference="78" description="Limit speed as a multiple of max_speed: above it the engine is overspeeding" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1" max="10" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="engine.overspeed_error" valueReference="79" description="0: an overspeed is a warning (logged, fmi2Warning); 1: it is an error that refuses the step" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="gearbox.ratio_1" valueReference="80" description="Ratio of gear 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.05" max="50" start="6"/>
    </ScalarVariable>
    <ScalarVariable name="gearbox.ratio_2" valueReference="81" description="Ratio of gear 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.05" max="50" start="3.6"/>
    </ScalarVariable>
    <ScalarVariable name="gearbox.ratio_3" valueReference="82" description="Ratio of gear 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.05" max="50" start="2.2"/>
    </ScalarVariable>
    <ScalarVariable name="gearbox.ratio_4" valueReference="83" description="Ratio of gear 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.05" max="50" start="1.4"/>
    </ScalarVariable>
    <ScalarVariable name="gearbox.ratio_5" valueReference="84" description="Ratio of gear 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.05" max="50" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="gearbox.ratio_R" valueReference="85" description="Ratio of reverse (magnitude)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.05" max="50" start="4.5"/>
    </ScalarVariable>
    <ScalarVariable name="gearbox.efficiency" valueReference="86" description="Mesh efficiency; losses oppose the power flow in driving and overrun" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.5" max="1" start="0.97"/>
    </ScalarVariable>
    <ScalarVariable name="gearbox.J_in" valueReference="87" description="Inertia of the input shaft with its gears" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-9" max="1000000" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="gearbox.J_out" valueReference="88" description="Inertia of the output shaft with its gears" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-9" max="1000000" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="halfshaft_2l.c" valueReference="89" description="Torsional stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0" max="10000000000" start="60000"/>
    </ScalarVariable>
    <ScalarVariable name="halfshaft_2l.k" valueReference="90" description="Internal (viscous) damping" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" max="100000000" start="50"/>
    </ScalarVariable>
    <ScalarVariable name="halfshaft_2l.phi_i" valueReference="91" description="Initial twist: the twist at which the shaft carries no torque is -phi_i" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="halfshaft_2r.c" valueReference="92" description="Torsional stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0" max="10000000000" start="60000"/>
    </ScalarVariable>
    <ScalarVariable name="halfshaft_2r.k" valueReference="93" description="Internal (viscous) damping" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" max="100000000" start="50"/>
    </ScalarVariable>
    <ScalarVariable name="halfshaft_2r.phi_i" valueReference="94" description="Initial twist: the twist at which the shaft carries no torque is -phi_i" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="input_shaft.c" valueReference="95" description="Torsional stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0" max="10000000000" start="5000"/>
    </ScalarVariable>
    <ScalarVariable name="input_shaft.k" valueReference="96" description="Internal (viscous) damping" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" max="100000000" start="10"/>
    </ScalarVariable>
    <ScalarVariable name="input_shaft.phi_i" valueReference="97" description="Initial twist: the twist at which the shaft carries no torque is -phi_i" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="propshaft.c" valueReference="98" description="Torsional stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0" max="10000000000" start="20000"/>
    </ScalarVariable>
    <ScalarVariable name="propshaft.k" valueReference="99" description="Internal (viscous) damping" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" max="100000000" start="20"/>
    </ScalarVariable>
    <ScalarVariable name="propshaft.phi_i" valueReference="100" description="Initial twist: the twist at which the shaft carries no torque is -phi_i" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.mass" valueReference="101" description="Vehicle mass (including wheels)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" displayUnit="t" min="1" max="1000000" start="18000"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.axles" valueReference="102" description="Number of axles (1-3)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="3" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.x_axle_2" valueReference="103" description="Axle 2 position behind the front axle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="50" start="4.2"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.x_axle_3" valueReference="104" description="Axle 3 position behind the front axle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="50" start="5.15"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.x_cg" valueReference="105" description="Centre of gravity behind the front axle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="50" start="2.6"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.h_cg" valueReference="106" description="Centre of gravity height" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="10" start="1.2"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.f_roll" valueReference="107" description="Rolling resistance coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="0.5" start="0.008"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.cd_a" valueReference="108" description="Drag coefficient times frontal area" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" min="0" max="100" start="5"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.rho_air" valueReference="109" description="Air density" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" min="0" max="10" start="1.2"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.g" valueReference="110" description="Gravitational acceleration" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0" max="100" start="9.81"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.v_start" valueReference="111" description="Initial vehicle speed" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" displayUnit="km/h" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_1l.J" valueReference="112" description="Inertia of wheel, tire and brake disc" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-6" max="10000" start="14"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_1l.r_e" valueReference="113" description="Effective rolling radius" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.05" max="3" start="0.52"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_1l.axle" valueReference="114" description="Axle the wheel is on (1 = front)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="3" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_1l.brake.mu" valueReference="115" description="Brake pad friction coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="2" start="0.4"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_1l.brake.R_m" valueReference="116" description="Brake mean friction radius" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.001" max="2" start="0.18"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_1l.brake.surfaces" valueReference="117" description="Brake friction surfaces" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="20" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_1l.brake.F_max" valueReference="118" description="Brake clamp force at full demand" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" displayUnit="kN" min="0" max="10000000" start="70000"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_1r.J" valueReference="119" description="Inertia of wheel, tire and brake disc" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-6" max="10000" start="14"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_1r.r_e" valueReference="120" description="Effective rolling radius" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.05" max="3" start="0.52"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_1r.axle" valueReference="121" description="Axle the wheel is on (1 = front)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="3" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_1r.brake.mu" valueReference="122" description="Brake pad friction coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="2" start="0.4"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_1r.brake.R_m" valueReference="123" description="Brake mean friction radius" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.001" max="2" start="0.18"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_1r.brake.surfaces" valueReference="124" description="Brake friction surfaces" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="20" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_1r.brake.F_max" valueReference="125" description="Brake clamp force at full demand" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" displayUnit="kN" min="0" max="10000000" start="70000"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_2l.J" valueReference="126" description="Inertia of wheel, tire and brake disc" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-6" max="10000" start="14"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_2l.r_e" valueReference="127" description="Effective rolling radius" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.05" max="3" start="0.52"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_2l.axle" valueReference="128" description="Axle the wheel is on (1 = front)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="3" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_2l.brake.mu" valueReference="129" description="Brake pad friction coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="2" start="0.4"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_2l.brake.R_m" valueReference="130" description="Brake mean friction radius" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.001" max="2" start="0.18"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_2l.brake.surfaces" valueReference="131" description="Brake friction surfaces" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="20" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_2l.brake.F_max" valueReference="132" description="Brake clamp force at full demand" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" displayUnit="kN" min="0" max="10000000" start="70000"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_2r.J" valueReference="133" description="Inertia of wheel, tire and brake disc" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-6" max="10000" start="14"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_2r.r_e" valueReference="134" description="Effective rolling radius" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.05" max="3" start="0.52"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_2r.axle" valueReference="135" description="Axle the wheel is on (1 = front)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="3" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_2r.brake.mu" valueReference="136" description="Brake pad friction coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="2" start="0.4"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_2r.brake.R_m" valueReference="137" description="Brake mean friction radius" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.001" max="2" start="0.18"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_2r.brake.surfaces" valueReference="138" description="Brake friction surfaces" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="20" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_2r.brake.F_max" valueReference="139" description="Brake clamp force at full demand" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" displayUnit="kN" min="0" max="10000000" start="70000"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_1l.tire" valueReference="140" description="Tire property file (.tir, PAC2002), relative to the description" causality="parameter" variability="fixed" initial="exact">
      <String start="315_80R22.5_pac2002.tir"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_1r.tire" valueReference="141" description="Tire property file (.tir, PAC2002), relative to the description" causality="parameter" variability="fixed" initial="exact">
      <String start="315_80R22.5_pac2002.tir"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_2l.tire" valueReference="142" description="Tire property file (.tir, PAC2002), relative to the description" causality="parameter" variability="fixed" initial="exact">
      <String start="315_80R22.5_pac2002.tir"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_2r.tire" valueReference="143" description="Tire property file (.tir, PAC2002), relative to the description" causality="parameter" variability="fixed" initial="exact">
      <String start="315_80R22.5_pac2002.tir"/>
    </ScalarVariable>
    <ScalarVariable name="solver.internal_step" valueReference="144" description="Internal step of the fixed-step solver: a longer communication step is cut into equal substeps no longer than this; a shorter one is served from a whole internal step computed ahead, its outputs interpolated (an input set inside that step is applied at its instant)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" displayUnit="ms" min="1e-6" max="0.1" start="0.004"/>
    </ScalarVariable>
    <ScalarVariable name="solver.method" valueReference="145" description="Solver: 1 = extrapolated linearly implicit Euler (ode14x-like), 2 = classic RK4 (non-stiff models only)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="solver.order" valueReference="146" description="Extrapolation order of the implicit solver (substep counts 1..order)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="6" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="external_control" valueReference="147" description="false: the built-in control block drives the vehicle (the paper&apos;s scenario); true: the command inputs do" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="throttle" valueReference="148" description="Throttle 0..1 (used when external_control)" causality="input" variability="continuous">
      <Real unit="1" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="start" valueReference="149" description="Starter: 1 cranks a stopped engine, 0 releases it (used when external_control)" causality="input" variability="continuous">
      <Real unit="1" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="clutch" valueReference="150" description="Clutch engagement 0 (open)..1 (closed) (used when external_control)" causality="input" variability="continuous">
      <Real unit="1" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="brake" valueReference="151" description="Brake demand 0..1 of every wheel (used when external_control)" causality="input" variability="continuous">
      <Real unit="1" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="diff_lock" valueReference="152" description="Lock of every differential 0..1 (used when external_control)" causality="input" variability="continuous">
      <Real unit="1" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="gear" valueReference="153" description="Gear: -1 reverse, 0 neutral, 1..5 forward (used when external_control)" causality="input" variability="discrete">
      <Integer min="-1" max="5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="slope" valueReference="154" description="Road slope, positive uphill" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-0.8" max="0.8" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="clutch.slip" valueReference="155" description="Slip speed, driving minus driven side" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="clutch.torque" valueReference="156" description="Transmitted torque" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="clutch.stuck" valueReference="157" description="1 when stuck, 0 when slipping or open" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="control.phase" valueReference="158" description="Phase of the control sequence" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="diff_rear.speed_left" valueReference="159" description="Left output speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="diff_rear.speed_right" valueReference="160" description="Right output speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="engine.speed" valueReference="161" description="Engine speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="engine.torque" valueReference="162" description="Engine torque on the crank: the map with the governors while running; the starter&apos;s and the stopped engine&apos;s drag otherwise" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="engine.power" valueReference="163" description="Engine power" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <ScalarVariable name="engine.running" valueReference="164" description="1 while the engine runs, 0 when stalled or stopped" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="engine.overspeed" valueReference="165" description="1 while the crank turns faster than overspeed_factor × max_speed" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="gearbox.gear" valueReference="166" description="Engaged gear (-1 reverse, 0 neutral)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="gearbox.speed_in" valueReference="167" description="Input shaft speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="gearbox.speed_out" valueReference="168" description="Output shaft speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="halfshaft_2l.T" valueReference="169" description="Shaft torque (eq. 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="halfshaft_2l.twist" valueReference="170" description="Twist" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="halfshaft_2r.T" valueReference="171" description="Shaft torque (eq. 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="halfshaft_2r.twist" valueReference="172" description="Twist" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="input_shaft.T" valueReference="173" description="Shaft torque (eq. 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="input_shaft.twist" valueReference="174" description="Twist" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="propshaft.T" valueReference="175" description="Shaft torque (eq. 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="propshaft.twist" valueReference="176" description="Twist" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.speed" valueReference="177" description="Vehicle speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.distance" valueReference="178" description="Distance travelled (odometer: never decreases)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.position" valueReference="179" description="Position along the road from the start (signed: rolling back lowers it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.acceleration" valueReference="180" description="Longitudinal acceleration" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.axle[1].Fz" valueReference="181" description="Vertical load of axle 1: the sum of the loads its tires used in the last step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.axle[2].Fz" valueReference="182" description="Vertical load of axle 2: the sum of the loads its tires used in the last step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.brake_torque" valueReference="183" description="Sum of the wheels&apos; brake torques, positive against forward rotation (negative while the brakes hold the vehicle against rolling back): the control block&apos;s brake_torque input" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_1l.speed" valueReference="184" description="Wheel speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_1l.Fx" valueReference="185" description="Longitudinal tire force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_1l.slip" valueReference="186" description="Transient longitudinal slip" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_1l.Fz" valueReference="187" description="Vertical tire load" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_1l.brake_torque" valueReference="188" description="Brake torque" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_1r.speed" valueReference="189" description="Wheel speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_1r.Fx" valueReference="190" description="Longitudinal tire force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_1r.slip" valueReference="191" description="Transient longitudinal slip" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_1r.Fz" valueReference="192" description="Vertical tire load" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_1r.brake_torque" valueReference="193" description="Brake torque" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_2l.speed" valueReference="194" description="Wheel speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_2l.Fx" valueReference="195" description="Longitudinal tire force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_2l.slip" valueReference="196" description="Transient longitudinal slip" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_2l.Fz" valueReference="197" description="Vertical tire load" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_2l.brake_torque" valueReference="198" description="Brake torque" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_2r.speed" valueReference="199" description="Wheel speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_2r.Fx" valueReference="200" description="Longitudinal tire force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_2r.slip" valueReference="201" description="Transient longitudinal slip" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_2r.Fz" valueReference="202" description="Vertical tire load" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_2r.brake_torque" valueReference="203" description="Brake torque" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="energy.engine_work" valueReference="204" description="Work the engine delivered to the crank since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" displayUnit="kJ"/>
    </ScalarVariable>
    <ScalarVariable name="energy.external_work" valueReference="205" description="Work of external torque sources since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" displayUnit="kJ"/>
    </ScalarVariable>
    <ScalarVariable name="energy.kinetic" valueReference="206" description="Kinetic energy gained since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" displayUnit="kJ"/>
    </ScalarVariable>
    <ScalarVariable name="energy.clutch" valueReference="207" description="Energy dissipated in clutch slip and lock-up" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" displayUnit="kJ"/>
    </ScalarVariable>
    <ScalarVariable name="energy.gears" valueReference="208" description="Energy lost in gear meshes, differentials and their locks" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" displayUnit="kJ"/>
    </ScalarVariable>
    <ScalarVariable name="energy.tire_slip" valueReference="209" description="Energy dissipated in tire slip" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" displayUnit="kJ"/>
    </ScalarVariable>
    <ScalarVariable name="energy.rolling" valueReference="210" description="Energy lost to rolling resistance" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" displayUnit="kJ"/>
    </ScalarVariable>
    <ScalarVariable name="energy.air" valueReference="211" description="Energy lost to air drag" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" displayUnit="kJ"/>
    </ScalarVariable>
    <ScalarVariable name="energy.brakes" valueReference="212" description="Energy dissipated in the brakes" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" displayUnit="kJ"/>
    </ScalarVariable>
    <ScalarVariable name="energy.shafts" valueReference="213" description="Energy dissipated in shaft damping" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" displayUnit="kJ"/>
    </ScalarVariable>
    <ScalarVariable name="energy.grade" valueReference="214" description="Potential energy gained on the slope" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" displayUnit="kJ"/>
    </ScalarVariable>
    <ScalarVariable name="energy.stored" valueReference="215" description="Elastic energy stored in shafts, tires and stuck couplings (change since the start)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" displayUnit="kJ"/>
    </ScalarVariable>
    <ScalarVariable name="energy.balance" valueReference="216" description="Residual of the energy audit (engine + external work minus everything above)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" displayUnit="kJ"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="156" dependencies=""/>
      <Unknown index="157" dependencies=""/>
      <Unknown index="158" dependencies=""/>
      <Unknown index="159" dependencies=""/>
      <Unknown index="160" dependencies=""/>
      <Unknown index="161" dependencies=""/>
      <Unknown index="162" dependencies=""/>
      <Unknown index="163" dependencies=""/>
      <Unknown index="164" dependencies=""/>
      <Unknown index="165" dependencies=""/>
      <Unknown index="166" dependencies=""/>
      <Unknown index="167" dependencies=""/>
      <Unknown index="168" dependencies=""/>
      <Unknown index="169" dependencies=""/>
      <Unknown index="170" dependencies=""/>
      <Unknown index="171" dependencies=""/>
      <Unknown index="172" dependencies=""/>
      <Unknown index="173" dependencies=""/>
      <Unknown index="174" dependencies=""/>
      <Unknown index="175" dependencies=""/>
      <Unknown index="176" dependencies=""/>
      <Unknown index="177" dependencies=""/>
      <Unknown index="178" dependencies=""/>
      <Unknown index="179" dependencies=""/>
      <Unknown index="180" dependencies=""/>
      <Unknown index="181" dependencies=""/>
      <Unknown index="182" dependencies=""/>
      <Unknown index="183" dependencies=""/>
      <Unknown index="184" dependencies=""/>
      <Unknown index="185" dependencies=""/>
      <Unknown index="186" dependencies=""/>
      <Unknown index="187" dependencies=""/>
      <Unknown index="188" dependencies=""/>
      <Unknown index="189" dependencies=""/>
      <Unknown index="190" dependencies=""/>
      <Unknown index="191" dependencies=""/>
      <Unknown index="192" dependencies=""/>
      <Unknown index="193" dependencies=""/>
      <Unknown index="194" dependencies=""/>
      <Unknown index="195" dependencies=""/>
      <Unknown index="196" dependencies=""/>
      <Unknown index="197" dependencies=""/>
      <Unknown index="198" dependencies=""/>
      <Unknown index="199" dependencies=""/>
      <Unknown index="200" dependencies=""/>
      <Unknown index="201" dependencies=""/>
      <Unknown index="202" dependencies=""/>
      <Unknown index="203" dependencies=""/>
      <Unknown index="204" dependencies=""/>
      <Unknown index="205" dependencies=""/>
      <Unknown index="206" dependencies=""/>
      <Unknown index="207" dependencies=""/>
      <Unknown index="208" dependencies=""/>
      <Unknown index="209" dependencies=""/>
      <Unknown index="210" dependencies=""/>
      <Unknown index="211" dependencies=""/>
      <Unknown index="212" dependencies=""/>
      <Unknown index="213" dependencies=""/>
      <Unknown index="214" dependencies=""/>
      <Unknown index="215" dependencies=""/>
      <Unknown index="216" dependencies=""/>
      <Unknown index="217" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="156"/>
      <Unknown index="157"/>
      <Unknown index="158"/>
      <Unknown index="159"/>
      <Unknown index="160"/>
      <Unknown index="161"/>
      <Unknown index="162"/>
      <Unknown index="163"/>
      <Unknown index="164"/>
      <Unknown index="165"/>
      <Unknown index="166"/>
      <Unknown index="167"/>
      <Unknown index="168"/>
      <Unknown index="169"/>
      <Unknown index="170"/>
      <Unknown index="171"/>
      <Unknown index="172"/>
      <Unknown index="173"/>
      <Unknown index="174"/>
      <Unknown index="175"/>
      <Unknown index="176"/>
      <Unknown index="177"/>
      <Unknown index="178"/>
      <Unknown index="179"/>
      <Unknown index="180"/>
      <Unknown index="181"/>
      <Unknown index="182"/>
      <Unknown index="183"/>
      <Unknown index="184"/>
      <Unknown index="185"/>
      <Unknown index="186"/>
      <Unknown index="187"/>
      <Unknown index="188"/>
      <Unknown index="189"/>
      <Unknown index="190"/>
      <Unknown index="191"/>
      <Unknown index="192"/>
      <Unknown index="193"/>
      <Unknown index="194"/>
      <Unknown index="195"/>
      <Unknown index="196"/>
      <Unknown index="197"/>
      <Unknown index="198"/>
      <Unknown index="199"/>
      <Unknown index="200"/>
      <Unknown index="201"/>
      <Unknown index="202"/>
      <Unknown index="203"/>
      <Unknown index="204"/>
      <Unknown index="205"/>
      <Unknown index="206"/>
      <Unknown index="207"/>
      <Unknown index="208"/>
      <Unknown index="209"/>
      <Unknown index="210"/>
      <Unknown index="211"/>
      <Unknown index="212"/>
      <Unknown index="213"/>
      <Unknown index="214"/>
      <Unknown index="215"/>
      <Unknown index="216"/>
      <Unknown index="217"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
