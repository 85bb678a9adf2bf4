<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="vehicle6x4" guid="{767e3ba5-b427-8ff1-a7b8-1f96608d45ce}" description="33 t 6x4 truck: engine, clutch, 7F+R gearbox, inter-axle and two axle differentials, six braked wheels, built-in control" author="powertrain-fmu contributors" version="0.1.0" generationTool="powertrain-fmu 0.1.0" license="MIT" generationDateAndTime="1970-01-01T00:00:00Z" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="vehicle6x4" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
  <DefaultExperiment startTime="0" stopTime="100" stepSize="0.02"/>
  <ModelVariables>
    <ScalarVariable name="bogie.ratio" valueReference="0" description="Ratio i of pinion speed to carrier speed" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.05" max="50" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="bogie.efficiency" valueReference="1" description="Mesh efficiency; losses oppose the power flow" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.5" max="1" start="0.98"/>
    </ScalarVariable>
    <ScalarVariable name="bogie.split" valueReference="2" description="Share s of the carrier torque sent to the left output (0.5 = open differential)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.01" max="0.99" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="bogie.J_in" valueReference="3" description="Inertia of the input pinion" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-9" max="1000000" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="bogie.J_l" valueReference="4" description="Inertia of the left side shaft gear" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-9" max="1000000" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="bogie.J_r" valueReference="5" description="Inertia of the right side shaft gear" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-9" max="1000000" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="bogie.lock_torque" valueReference="6" description="Torque capacity of the closed lock between the two sides" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" max="100000000" start="50000"/>
    </ScalarVariable>
    <ScalarVariable name="clutch.r_o" valueReference="7" description="Outer radius of the friction lining" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.001" max="2" start="0.215"/>
    </ScalarVariable>
    <ScalarVariable name="clutch.r_i" valueReference="8" description="Inner radius of the friction lining (&lt; r_o)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0" max="2" start="0.125"/>
    </ScalarVariable>
    <ScalarVariable name="clutch.surfaces" valueReference="9" description="Number of friction surfaces N" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="40" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="clutch.mu_k" valueReference="10" description="Kinetic friction coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="2" start="0.27"/>
    </ScalarVariable>
    <ScalarVariable name="clutch.mu_s" valueReference="11" description="Static friction coefficient (&gt;= mu_k)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="2" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="clutch.F_max" valueReference="12" description="Clamp force at full engagement" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" displayUnit="kN" min="0" max="10000000" start="30000"/>
    </ScalarVariable>
    <ScalarVariable name="clutch.uniform_pressure" valueReference="13" description="Effective radius: 0 = uniform wear (r_o+r_i)/2, 1 = uniform pressure" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="clutch.J_1" valueReference="14" description="Inertia of the driving side (pressure plate)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-9" max="1000000" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="clutch.J_2" valueReference="15" description="Inertia of the driven side (disc and input shaft)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-9" max="1000000" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="control.start_delay" valueReference="16" description="Time standing still (clutch open, lowest gear) before moving off" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="1000000" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="control.launch_time" valueReference="17" description="Clutch closing time when moving off" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="1000" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="control.launch_throttle" valueReference="18" description="Throttle while the clutch closes at moving off" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" displayUnit="%" min="0" max="1" start="0.6"/>
    </ScalarVariable>
    <ScalarVariable name="control.drive_throttle" valueReference="19" description="Throttle while driving between shifts" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" displayUnit="%" min="0" max="1" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="control.upshift_speed" valueReference="20" description="Engine speed at which the next gear is selected" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0" max="10000" start="188.49555921538757"/>
    </ScalarVariable>
    <ScalarVariable name="control.shift_open_time" valueReference="21" description="Clutch opening time at a shift, from the torque reversal (in neutral)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="100" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="control.shift_change_time" valueReference="22" description="Gear change time (neutral, clutch open)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="100" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="control.shift_close_time" valueReference="23" description="Clutch closing time after a shift (then the drive throttle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="100" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="control.brake_engine_speed" valueReference="24" description="Engine speed in top gear at which the run ends by braking" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0" max="10000" start="198.96753472735355"/>
    </ScalarVariable>
    <ScalarVariable name="control.brake_vehicle_speed" valueReference="25" description="Vehicle speed in top gear at which the run ends by braking" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" displayUnit="km/h" min="0" max="1000" start="23.61111111111111"/>
    </ScalarVariable>
    <ScalarVariable name="control.brake_clutch_open_time" valueReference="26" description="Clutch opening time when the braking starts" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="100" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="control.brake_ramp_time" valueReference="27" description="Time over which the brake rises to its level" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="100" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="control.brake_level" valueReference="28" description="Brake demand (fraction of the maximum clamp force) when stopping and holding, and standing before the launch (hill hold)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" displayUnit="%" min="0" max="1" start="0.6"/>
    </ScalarVariable>
    <ScalarVariable name="control.n_gears" valueReference="29" description="Number of forward gears used (an integer): shifts go 1, 2, ..., n_gears" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="32" start="7"/>
    </ScalarVariable>
    <ScalarVariable name="control.standstill_speed" valueReference="30" description="Vehicle speed below which the vehicle counts as stopped (then the brakes hold)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" displayUnit="km/h" min="0" max="10" start="0.005"/>
    </ScalarVariable>
    <ScalarVariable name="control.stop_release_speed" valueReference="31" description="Speed below which the brake demand eases off towards stop_brake_level for a stop without a jerk (0: no easing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" displayUnit="km/h" min="0" max="100" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="control.stop_brake_level" valueReference="32" description="Brake demand at the moment of standstill when easing off" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" displayUnit="%" min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="control.throttle_rise_time" valueReference="33" description="Time the throttle takes to rise from 0 to 1 after the launch and after each shift (a pedal, not a step, which would excite the driveline&apos;s shuffle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="100" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="control.upshift_pull_time" valueReference="34" description="Time the clutch must have been locked at the drive throttle before an upshift" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="1000" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="control.lock_slip_speed" valueReference="35" description="Clutch slip speed up to which the clutch counts as locked" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0" max="1000" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="control.shift_unload_time" valueReference="36" description="Time the throttle takes to fall from 1 to 0 at the start of a shift, the clutch kept closed; the gear comes out (then the clutch opens) once the clutch torque has reversed, at the latest this time after the throttle reached 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="100" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="control.launch_hold_speed" valueReference="37" description="Engine speed below which the clutch closes more slowly when moving off, and stops closing at launch_open_speed (0: the clutch closes on schedule whatever the engine does)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0" max="10000" start="62.83185307179586"/>
    </ScalarVariable>
    <ScalarVariable name="control.launch_open_speed" valueReference="38" description="Engine speed below which the clutch opens again when moving off, ten times as fast as it closes on schedule from 100 rpm below (the driver keeps the engine from stalling)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0" max="10000" start="52.35987755982988"/>
    </ScalarVariable>
    <ScalarVariable name="diff_middle.ratio" valueReference="39" description="Ratio i of pinion speed to carrier speed" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.05" max="50" start="4.7"/>
    </ScalarVariable>
    <ScalarVariable name="diff_middle.efficiency" valueReference="40" description="Mesh efficiency; losses oppose the power flow" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.5" max="1" start="0.96"/>
    </ScalarVariable>
    <ScalarVariable name="diff_middle.split" valueReference="41" description="Share s of the carrier torque sent to the left output (0.5 = open differential)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.01" max="0.99" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="diff_middle.J_in" valueReference="42" description="Inertia of the input pinion" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-9" max="1000000" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="diff_middle.J_l" valueReference="43" description="Inertia of the left side shaft gear" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-9" max="1000000" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="diff_middle.J_r" valueReference="44" description="Inertia of the right side shaft gear" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-9" max="1000000" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="diff_middle.lock_torque" valueReference="45" description="Torque capacity of the closed lock between the two sides" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" max="100000000" start="50000"/>
    </ScalarVariable>
    <ScalarVariable name="diff_rear.ratio" valueReference="46" description="Ratio i of pinion speed to carrier speed" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.05" max="50" start="4.7"/>
    </ScalarVariable>
    <ScalarVariable name="diff_rear.efficiency" valueReference="47" description="Mesh efficiency; losses oppose the power flow" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.5" max="1" start="0.96"/>
    </ScalarVariable>
    <ScalarVariable name="diff_rear.split" valueReference="48" description="Share s of the carrier torque sent to the left output (0.5 = open differential)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.01" max="0.99" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="diff_rear.J_in" valueReference="49" description="Inertia of the input pinion" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-9" max="1000000" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="diff_rear.J_l" valueReference="50" description="Inertia of the left side shaft gear" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-9" max="1000000" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="diff_rear.J_r" valueReference="51" description="Inertia of the right side shaft gear" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-9" max="1000000" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="diff_rear.lock_torque" valueReference="52" description="Torque capacity of the closed lock between the two sides" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" max="100000000" start="50000"/>
    </ScalarVariable>
    <ScalarVariable name="engine.J" valueReference="53" description="Inertia of the crank mechanism and flywheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.0001" max="10000" start="3.5"/>
    </ScalarVariable>
    <ScalarVariable name="engine.idle_speed" valueReference="54" description="Idle speed held by the idle governor" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="1" max="2000" start="68.06784082777885"/>
    </ScalarVariable>
    <ScalarVariable name="engine.max_speed" valueReference="55" description="Governed maximum speed: full fuel available up to here" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="1" max="5000" start="219.9114857512855"/>
    </ScalarVariable>
    <ScalarVariable name="engine.cut_speed" valueReference="56" description="Fuel cut speed: the governor droops the fuel linearly to zero at this speed" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="1" max="5000" start="230.3834612632515"/>
    </ScalarVariable>
    <ScalarVariable name="engine.b" valueReference="57" description="Additional viscous friction (the default curves are net torques already)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="engine.idle_gain" valueReference="58" description="Idle governor gain K: fuel fraction added per relative speed deficit below idle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1000" start="20"/>
    </ScalarVariable>
    <ScalarVariable name="engine.w_start" valueReference="59" description="Initial crank speed" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="-10000" max="10000" start="68.06784082777885"/>
    </ScalarVariable>
    <ScalarVariable name="engine.table.speed[1]" valueReference="60" description="Speed of an engine-curve table point (shared by the full-load and motoring curves; strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0" max="5000" start="62.83185307179586"/>
    </ScalarVariable>
    <ScalarVariable name="engine.table.speed[2]" valueReference="61" description="Speed of an engine-curve table point (shared by the full-load and motoring curves; strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0" max="5000" start="83.7758040957278"/>
    </ScalarVariable>
    <ScalarVariable name="engine.table.speed[3]" valueReference="62" description="Speed of an engine-curve table point (shared by the full-load and motoring curves; strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0" max="5000" start="104.71975511965977"/>
    </ScalarVariable>
    <ScalarVariable name="engine.table.speed[4]" valueReference="63" description="Speed of an engine-curve table point (shared by the full-load and motoring curves; strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0" max="5000" start="115.19173063162575"/>
    </ScalarVariable>
    <ScalarVariable name="engine.table.speed[5]" valueReference="64" description="Speed of an engine-curve table point (shared by the full-load and motoring curves; strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0" max="5000" start="136.1356816555577"/>
    </ScalarVariable>
    <ScalarVariable name="engine.table.speed[6]" valueReference="65" description="Speed of an engine-curve table point (shared by the full-load and motoring curves; strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0" max="5000" start="157.07963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="engine.table.speed[7]" valueReference="66" description="Speed of an engine-curve table point (shared by the full-load and motoring curves; strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0" max="5000" start="188.49555921538757"/>
    </ScalarVariable>
    <ScalarVariable name="engine.table.speed[8]" valueReference="67" description="Speed of an engine-curve table point (shared by the full-load and motoring curves; strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0" max="5000" start="209.43951023931953"/>
    </ScalarVariable>
    <ScalarVariable name="engine.table.speed[9]" valueReference="68" description="Speed of an engine-curve table point (shared by the full-load and motoring curves; strictly increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0" max="5000" start="219.9114857512855"/>
    </ScalarVariable>
    <ScalarVariable name="engine.full_load.torque[1]" valueReference="69" description="Full-fuel torque T_max at the table speed of the same index" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-100000" max="100000" start="1300"/>
    </ScalarVariable>
    <ScalarVariable name="engine.full_load.torque[2]" valueReference="70" description="Full-fuel torque T_max at the table speed of the same index" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-100000" max="100000" start="1750"/>
    </ScalarVariable>
    <ScalarVariable name="engine.full_load.torque[3]" valueReference="71" description="Full-fuel torque T_max at the table speed of the same index" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-100000" max="100000" start="2050"/>
    </ScalarVariable>
    <ScalarVariable name="engine.full_load.torque[4]" valueReference="72" description="Full-fuel torque T_max at the table speed of the same index" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-100000" max="100000" start="2100"/>
    </ScalarVariable>
    <ScalarVariable name="engine.full_load.torque[5]" valueReference="73" description="Full-fuel torque T_max at the table speed of the same index" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-100000" max="100000" start="2080"/>
    </ScalarVariable>
    <ScalarVariable name="engine.full_load.torque[6]" valueReference="74" description="Full-fuel torque T_max at the table speed of the same index" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-100000" max="100000" start="1950"/>
    </ScalarVariable>
    <ScalarVariable name="engine.full_load.torque[7]" valueReference="75" description="Full-fuel torque T_max at the table speed of the same index" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-100000" max="100000" start="1724"/>
    </ScalarVariable>
    <ScalarVariable name="engine.full_load.torque[8]" valueReference="76" description="Full-fuel torque T_max at the table speed of the same index" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-100000" max="100000" start="1450"/>
    </ScalarVariable>
    <ScalarVariable name="engine.full_load.torque[9]" valueReference="77" description="Full-fuel torque T_max at the table speed of the same index" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-100000" max="100000" start="1250"/>
    </ScalarVariable>
    <ScalarVariable name="engine.motoring.torque[1]" valueReference="78" description="Zero-fuel (motoring) torque T_min at the table speed of the same index" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-100000" max="100000" start="-80"/>
    </ScalarVariable>
    <ScalarVariable name="engine.motoring.torque[2]" valueReference="79" description="Zero-fuel (motoring) torque T_min at the table speed of the same index" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-100000" max="100000" start="-98.66666666666667"/>
    </ScalarVariable>
    <ScalarVariable name="engine.motoring.torque[3]" valueReference="80" description="Zero-fuel (motoring) torque T_min at the table speed of the same index" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-100000" max="100000" start="-117.33333333333334"/>
    </ScalarVariable>
    <ScalarVariable name="engine.motoring.torque[4]" valueReference="81" description="Zero-fuel (motoring) torque T_min at the table speed of the same index" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-100000" max="100000" start="-126.66666666666666"/>
    </ScalarVariable>
    <ScalarVariable name="engine.motoring.torque[5]" valueReference="82" description="Zero-fuel (motoring) torque T_min at the table speed of the same index" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-100000" max="100000" start="-145.33333333333331"/>
    </ScalarVariable>
    <ScalarVariable name="engine.motoring.torque[6]" valueReference="83" description="Zero-fuel (motoring) torque T_min at the table speed of the same index" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-100000" max="100000" start="-164"/>
    </ScalarVariable>
    <ScalarVariable name="engine.motoring.torque[7]" valueReference="84" description="Zero-fuel (motoring) torque T_min at the table speed of the same index" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-100000" max="100000" start="-192"/>
    </ScalarVariable>
    <ScalarVariable name="engine.motoring.torque[8]" valueReference="85" description="Zero-fuel (motoring) torque T_min at the table speed of the same index" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-100000" max="100000" start="-210.66666666666666"/>
    </ScalarVariable>
    <ScalarVariable name="engine.motoring.torque[9]" valueReference="86" description="Zero-fuel (motoring) torque T_min at the table speed of the same index" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-100000" max="100000" start="-220"/>
    </ScalarVariable>
    <ScalarVariable name="engine.w_stall" valueReference="87" description="A running engine that has run faster stalls below this speed" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0" max="1000" start="31.41592653589793"/>
    </ScalarVariable>
    <ScalarVariable name="engine.w_fire" valueReference="88" description="A cranked engine fires at this speed" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0.001" max="1000" start="15.707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="engine.T_drag" valueReference="89" description="Friction and compression torque of the stopped engine (static and kinetic)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" max="100000" start="150"/>
    </ScalarVariable>
    <ScalarVariable name="engine.T_starter" valueReference="90" description="Starter torque at standstill" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" max="100000" start="500"/>
    </ScalarVariable>
    <ScalarVariable name="engine.w_starter" valueReference="91" description="Starter no-load speed (its torque falls linearly to zero there)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0.001" max="1000" start="26.17993877991494"/>
    </ScalarVariable>
    <ScalarVariable name="engine.overspeed_factor" valueReference="92" description="Limit speed as a multiple of max_speed: above it the engine is overspeeding" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1" max="10" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="engine.overspeed_error" valueReference="93" description="0: an overspeed is a warning (logged, fmi2Warning); 1: it is an error that refuses the step" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="gearbox.ratio_1" valueReference="94" description="Ratio of gear 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.05" max="50" start="7.53"/>
    </ScalarVariable>
    <ScalarVariable name="gearbox.ratio_2" valueReference="95" description="Ratio of gear 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.05" max="50" start="5.38"/>
    </ScalarVariable>
    <ScalarVariable name="gearbox.ratio_3" valueReference="96" description="Ratio of gear 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.05" max="50" start="3.84"/>
    </ScalarVariable>
    <ScalarVariable name="gearbox.ratio_4" valueReference="97" description="Ratio of gear 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.05" max="50" start="2.74"/>
    </ScalarVariable>
    <ScalarVariable name="gearbox.ratio_5" valueReference="98" description="Ratio of gear 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.05" max="50" start="1.96"/>
    </ScalarVariable>
    <ScalarVariable name="gearbox.ratio_6" valueReference="99" description="Ratio of gear 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.05" max="50" start="1.4"/>
    </ScalarVariable>
    <ScalarVariable name="gearbox.ratio_7" valueReference="100" description="Ratio of gear 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.05" max="50" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="gearbox.ratio_R" valueReference="101" description="Ratio of reverse (magnitude)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.05" max="50" start="7"/>
    </ScalarVariable>
    <ScalarVariable name="gearbox.range_normal" valueReference="102" description="Ratio of the normal range" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.05" max="50" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="gearbox.range_reduced" valueReference="103" description="Ratio of the reduced range" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.05" max="50" start="1.7"/>
    </ScalarVariable>
    <ScalarVariable name="gearbox.efficiency" valueReference="104" description="Mesh efficiency; losses oppose the power flow in driving and overrun" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.5" max="1" start="0.97"/>
    </ScalarVariable>
    <ScalarVariable name="gearbox.J_in" valueReference="105" description="Inertia of the input shaft with its gears" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-9" max="1000000" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="gearbox.J_out" valueReference="106" description="Inertia of the output shaft with its gears" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-9" max="1000000" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="halfshaft_2l.c" valueReference="107" description="Torsional stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0" max="10000000000" start="60000"/>
    </ScalarVariable>
    <ScalarVariable name="halfshaft_2l.k" valueReference="108" description="Internal (viscous) damping" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" max="100000000" start="50"/>
    </ScalarVariable>
    <ScalarVariable name="halfshaft_2l.phi_i" valueReference="109" description="Initial twist: the twist at which the shaft carries no torque is -phi_i" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="halfshaft_2r.c" valueReference="110" description="Torsional stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0" max="10000000000" start="60000"/>
    </ScalarVariable>
    <ScalarVariable name="halfshaft_2r.k" valueReference="111" description="Internal (viscous) damping" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" max="100000000" start="50"/>
    </ScalarVariable>
    <ScalarVariable name="halfshaft_2r.phi_i" valueReference="112" description="Initial twist: the twist at which the shaft carries no torque is -phi_i" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="halfshaft_3l.c" valueReference="113" description="Torsional stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0" max="10000000000" start="60000"/>
    </ScalarVariable>
    <ScalarVariable name="halfshaft_3l.k" valueReference="114" description="Internal (viscous) damping" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" max="100000000" start="50"/>
    </ScalarVariable>
    <ScalarVariable name="halfshaft_3l.phi_i" valueReference="115" description="Initial twist: the twist at which the shaft carries no torque is -phi_i" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="halfshaft_3r.c" valueReference="116" description="Torsional stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0" max="10000000000" start="60000"/>
    </ScalarVariable>
    <ScalarVariable name="halfshaft_3r.k" valueReference="117" description="Internal (viscous) damping" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" max="100000000" start="50"/>
    </ScalarVariable>
    <ScalarVariable name="halfshaft_3r.phi_i" valueReference="118" description="Initial twist: the twist at which the shaft carries no torque is -phi_i" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="input_shaft.c" valueReference="119" description="Torsional stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0" max="10000000000" start="5000"/>
    </ScalarVariable>
    <ScalarVariable name="input_shaft.k" valueReference="120" description="Internal (viscous) damping" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" max="100000000" start="10"/>
    </ScalarVariable>
    <ScalarVariable name="input_shaft.phi_i" valueReference="121" description="Initial twist: the twist at which the shaft carries no torque is -phi_i" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="propshaft.c" valueReference="122" description="Torsional stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0" max="10000000000" start="20000"/>
    </ScalarVariable>
    <ScalarVariable name="propshaft.k" valueReference="123" description="Internal (viscous) damping" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" max="100000000" start="20"/>
    </ScalarVariable>
    <ScalarVariable name="propshaft.phi_i" valueReference="124" description="Initial twist: the twist at which the shaft carries no torque is -phi_i" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="propshaft_back.c" valueReference="125" description="Torsional stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0" max="10000000000" start="20000"/>
    </ScalarVariable>
    <ScalarVariable name="propshaft_back.k" valueReference="126" description="Internal (viscous) damping" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" max="100000000" start="20"/>
    </ScalarVariable>
    <ScalarVariable name="propshaft_back.phi_i" valueReference="127" description="Initial twist: the twist at which the shaft carries no torque is -phi_i" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="propshaft_middle.c" valueReference="128" description="Torsional stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0" max="10000000000" start="20000"/>
    </ScalarVariable>
    <ScalarVariable name="propshaft_middle.k" valueReference="129" description="Internal (viscous) damping" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" max="100000000" start="20"/>
    </ScalarVariable>
    <ScalarVariable name="propshaft_middle.phi_i" valueReference="130" description="Initial twist: the twist at which the shaft carries no torque is -phi_i" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.mass" valueReference="131" description="Vehicle mass (including wheels)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" displayUnit="t" min="1" max="1000000" start="33000"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.axles" valueReference="132" description="Number of axles (1-3)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="3" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.x_axle_2" valueReference="133" description="Axle 2 position behind the front axle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="50" start="3.6"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.x_axle_3" valueReference="134" description="Axle 3 position behind the front axle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="50" start="4.95"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.x_cg" valueReference="135" description="Centre of gravity behind the front axle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="50" start="3.1"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.h_cg" valueReference="136" description="Centre of gravity height" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="10" start="1.4"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.f_roll" valueReference="137" description="Rolling resistance coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="0.5" start="0.008"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.cd_a" valueReference="138" description="Drag coefficient times frontal area" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" min="0" max="100" start="5.25"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.rho_air" valueReference="139" description="Air density" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" min="0" max="10" start="1.2"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.g" valueReference="140" description="Gravitational acceleration" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0" max="100" start="9.81"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.v_start" valueReference="141" description="Initial vehicle speed" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" displayUnit="km/h" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_1l.J" valueReference="142" description="Inertia of wheel, tire and brake disc" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-6" max="10000" start="14"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_1l.r_e" valueReference="143" description="Effective rolling radius" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.05" max="3" start="0.52"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_1l.axle" valueReference="144" description="Axle the wheel is on (1 = front)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="3" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_1l.brake.mu" valueReference="145" description="Brake pad friction coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="2" start="0.4"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_1l.brake.R_m" valueReference="146" description="Brake mean friction radius" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.001" max="2" start="0.18"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_1l.brake.surfaces" valueReference="147" description="Brake friction surfaces" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="20" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_1l.brake.F_max" valueReference="148" description="Brake clamp force at full demand" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" displayUnit="kN" min="0" max="10000000" start="70000"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_1r.J" valueReference="149" description="Inertia of wheel, tire and brake disc" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-6" max="10000" start="14"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_1r.r_e" valueReference="150" description="Effective rolling radius" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.05" max="3" start="0.52"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_1r.axle" valueReference="151" description="Axle the wheel is on (1 = front)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="3" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_1r.brake.mu" valueReference="152" description="Brake pad friction coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="2" start="0.4"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_1r.brake.R_m" valueReference="153" description="Brake mean friction radius" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.001" max="2" start="0.18"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_1r.brake.surfaces" valueReference="154" description="Brake friction surfaces" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="20" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_1r.brake.F_max" valueReference="155" description="Brake clamp force at full demand" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" displayUnit="kN" min="0" max="10000000" start="70000"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_2l.J" valueReference="156" description="Inertia of wheel, tire and brake disc" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-6" max="10000" start="14"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_2l.r_e" valueReference="157" description="Effective rolling radius" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.05" max="3" start="0.52"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_2l.axle" valueReference="158" description="Axle the wheel is on (1 = front)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="3" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_2l.brake.mu" valueReference="159" description="Brake pad friction coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="2" start="0.4"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_2l.brake.R_m" valueReference="160" description="Brake mean friction radius" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.001" max="2" start="0.18"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_2l.brake.surfaces" valueReference="161" description="Brake friction surfaces" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="20" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_2l.brake.F_max" valueReference="162" description="Brake clamp force at full demand" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" displayUnit="kN" min="0" max="10000000" start="70000"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_2r.J" valueReference="163" description="Inertia of wheel, tire and brake disc" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-6" max="10000" start="14"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_2r.r_e" valueReference="164" description="Effective rolling radius" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.05" max="3" start="0.52"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_2r.axle" valueReference="165" description="Axle the wheel is on (1 = front)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="3" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_2r.brake.mu" valueReference="166" description="Brake pad friction coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="2" start="0.4"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_2r.brake.R_m" valueReference="167" description="Brake mean friction radius" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.001" max="2" start="0.18"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_2r.brake.surfaces" valueReference="168" description="Brake friction surfaces" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="20" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_2r.brake.F_max" valueReference="169" description="Brake clamp force at full demand" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" displayUnit="kN" min="0" max="10000000" start="70000"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_3l.J" valueReference="170" description="Inertia of wheel, tire and brake disc" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-6" max="10000" start="14"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_3l.r_e" valueReference="171" description="Effective rolling radius" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.05" max="3" start="0.52"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_3l.axle" valueReference="172" description="Axle the wheel is on (1 = front)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="3" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_3l.brake.mu" valueReference="173" description="Brake pad friction coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="2" start="0.4"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_3l.brake.R_m" valueReference="174" description="Brake mean friction radius" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.001" max="2" start="0.18"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_3l.brake.surfaces" valueReference="175" description="Brake friction surfaces" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="20" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_3l.brake.F_max" valueReference="176" description="Brake clamp force at full demand" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" displayUnit="kN" min="0" max="10000000" start="70000"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_3r.J" valueReference="177" description="Inertia of wheel, tire and brake disc" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-6" max="10000" start="14"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_3r.r_e" valueReference="178" description="Effective rolling radius" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.05" max="3" start="0.52"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_3r.axle" valueReference="179" description="Axle the wheel is on (1 = front)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="3" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_3r.brake.mu" valueReference="180" description="Brake pad friction coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="2" start="0.4"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_3r.brake.R_m" valueReference="181" description="Brake mean friction radius" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.001" max="2" start="0.18"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_3r.brake.surfaces" valueReference="182" description="Brake friction surfaces" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="20" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_3r.brake.F_max" valueReference="183" description="Brake clamp force at full demand" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" displayUnit="kN" min="0" max="10000000" start="70000"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_1l.tire" valueReference="184" description="Tire property file (.tir, PAC2002), relative to the description" causality="parameter" variability="fixed" initial="exact">
      <String start="315_80R22.5_pac2002.tir"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_1r.tire" valueReference="185" description="Tire property file (.tir, PAC2002), relative to the description" causality="parameter" variability="fixed" initial="exact">
      <String start="315_80R22.5_pac2002.tir"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_2l.tire" valueReference="186" description="Tire property file (.tir, PAC2002), relative to the description" causality="parameter" variability="fixed" initial="exact">
      <String start="315_80R22.5_pac2002.tir"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_2r.tire" valueReference="187" description="Tire property file (.tir, PAC2002), relative to the description" causality="parameter" variability="fixed" initial="exact">
      <String start="315_80R22.5_pac2002.tir"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_3l.tire" valueReference="188" description="Tire property file (.tir, PAC2002), relative to the description" causality="parameter" variability="fixed" initial="exact">
      <String start="315_80R22.5_pac2002.tir"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_3r.tire" valueReference="189" description="Tire property file (.tir, PAC2002), relative to the description" causality="parameter" variability="fixed" initial="exact">
      <String start="315_80R22.5_pac2002.tir"/>
    </ScalarVariable>
    <ScalarVariable name="solver.internal_step" valueReference="190" description="Internal step of the fixed-step solver: a longer communication step is cut into equal substeps no longer than this; a shorter one is served from a whole internal step computed ahead, its outputs interpolated (an input set inside that step is applied at its instant)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" displayUnit="ms" min="1e-6" max="0.1" start="0.004"/>
    </ScalarVariable>
    <ScalarVariable name="solver.method" valueReference="191" description="Solver: 1 = extrapolated linearly implicit Euler (ode14x-like), 2 = classic RK4 (non-stiff models only)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="solver.order" valueReference="192" description="Extrapolation order of the implicit solver (substep counts 1..order)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="6" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="external_control" valueReference="193" description="false: the built-in control block drives the vehicle (the paper&apos;s scenario); true: the command inputs do" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="throttle" valueReference="194" description="Throttle 0..1 (used when external_control)" causality="input" variability="continuous">
      <Real unit="1" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="start" valueReference="195" description="Starter: 1 cranks a stopped engine, 0 releases it (used when external_control)" causality="input" variability="continuous">
      <Real unit="1" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="clutch" valueReference="196" description="Clutch engagement 0 (open)..1 (closed) (used when external_control)" causality="input" variability="continuous">
      <Real unit="1" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="brake" valueReference="197" description="Brake demand 0..1 of every wheel (used when external_control)" causality="input" variability="continuous">
      <Real unit="1" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="diff_lock" valueReference="198" description="Lock of every differential 0..1 (used when external_control)" causality="input" variability="continuous">
      <Real unit="1" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="gear" valueReference="199" description="Gear: -1 reverse, 0 neutral, 1..7 forward (used when external_control)" causality="input" variability="discrete">
      <Integer min="-1" max="7" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="range" valueReference="200" description="Range: 0 normal, 1 reduced (used when external_control)" causality="input" variability="discrete">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="slope" valueReference="201" description="Road slope, positive uphill" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-0.8" max="0.8" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="bogie.speed_left" valueReference="202" description="Left output speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="bogie.speed_right" valueReference="203" description="Right output speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="clutch.slip" valueReference="204" description="Slip speed, driving minus driven side" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="clutch.torque" valueReference="205" description="Transmitted torque" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="clutch.stuck" valueReference="206" description="1 when stuck, 0 when slipping or open" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="control.phase" valueReference="207" description="Phase of the control sequence" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="diff_middle.speed_left" valueReference="208" description="Left output speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="diff_middle.speed_right" valueReference="209" description="Right output speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="diff_rear.speed_left" valueReference="210" description="Left output speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="diff_rear.speed_right" valueReference="211" description="Right output speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="engine.speed" valueReference="212" description="Engine speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="engine.torque" valueReference="213" description="Engine torque on the crank: the map with the governors while running; the starter&apos;s and the stopped engine&apos;s drag otherwise" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="engine.power" valueReference="214" description="Engine power" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <ScalarVariable name="engine.running" valueReference="215" description="1 while the engine runs, 0 when stalled or stopped" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="engine.overspeed" valueReference="216" description="1 while the crank turns faster than overspeed_factor × max_speed" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="gearbox.gear" valueReference="217" description="Engaged gear (-1 reverse, 0 neutral)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="gearbox.speed_in" valueReference="218" description="Input shaft speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="gearbox.speed_out" valueReference="219" description="Output shaft speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="halfshaft_2l.T" valueReference="220" description="Shaft torque (eq. 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="halfshaft_2l.twist" valueReference="221" description="Twist" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="halfshaft_2r.T" valueReference="222" description="Shaft torque (eq. 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="halfshaft_2r.twist" valueReference="223" description="Twist" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="halfshaft_3l.T" valueReference="224" description="Shaft torque (eq. 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="halfshaft_3l.twist" valueReference="225" description="Twist" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="halfshaft_3r.T" valueReference="226" description="Shaft torque (eq. 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="halfshaft_3r.twist" valueReference="227" description="Twist" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="input_shaft.T" valueReference="228" description="Shaft torque (eq. 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="input_shaft.twist" valueReference="229" description="Twist" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="propshaft.T" valueReference="230" description="Shaft torque (eq. 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="propshaft.twist" valueReference="231" description="Twist" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="propshaft_back.T" valueReference="232" description="Shaft torque (eq. 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="propshaft_back.twist" valueReference="233" description="Twist" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="propshaft_middle.T" valueReference="234" description="Shaft torque (eq. 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="propshaft_middle.twist" valueReference="235" description="Twist" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.speed" valueReference="236" description="Vehicle speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.distance" valueReference="237" description="Distance travelled (odometer: never decreases)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.position" valueReference="238" description="Position along the road from the start (signed: rolling back lowers it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.acceleration" valueReference="239" description="Longitudinal acceleration" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.axle[1].Fz" valueReference="240" description="Vertical load of axle 1: the sum of the loads its tires used in the last step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.axle[2].Fz" valueReference="241" description="Vertical load of axle 2: the sum of the loads its tires used in the last step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.axle[3].Fz" valueReference="242" description="Vertical load of axle 3: the sum of the loads its tires used in the last step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.brake_torque" valueReference="243" description="Sum of the wheels&apos; brake torques, positive against forward rotation (negative while the brakes hold the vehicle against rolling back): the control block&apos;s brake_torque input" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_1l.speed" valueReference="244" description="Wheel speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_1l.Fx" valueReference="245" description="Longitudinal tire force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_1l.slip" valueReference="246" description="Transient longitudinal slip" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_1l.Fz" valueReference="247" description="Vertical tire load" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_1l.brake_torque" valueReference="248" description="Brake torque" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_1r.speed" valueReference="249" description="Wheel speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_1r.Fx" valueReference="250" description="Longitudinal tire force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_1r.slip" valueReference="251" description="Transient longitudinal slip" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_1r.Fz" valueReference="252" description="Vertical tire load" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_1r.brake_torque" valueReference="253" description="Brake torque" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_2l.speed" valueReference="254" description="Wheel speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_2l.Fx" valueReference="255" description="Longitudinal tire force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_2l.slip" valueReference="256" description="Transient longitudinal slip" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_2l.Fz" valueReference="257" description="Vertical tire load" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_2l.brake_torque" valueReference="258" description="Brake torque" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_2r.speed" valueReference="259" description="Wheel speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_2r.Fx" valueReference="260" description="Longitudinal tire force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_2r.slip" valueReference="261" description="Transient longitudinal slip" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_2r.Fz" valueReference="262" description="Vertical tire load" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_2r.brake_torque" valueReference="263" description="Brake torque" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_3l.speed" valueReference="264" description="Wheel speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_3l.Fx" valueReference="265" description="Longitudinal tire force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_3l.slip" valueReference="266" description="Transient longitudinal slip" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_3l.Fz" valueReference="267" description="Vertical tire load" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_3l.brake_torque" valueReference="268" description="Brake torque" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_3r.speed" valueReference="269" description="Wheel speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_3r.Fx" valueReference="270" description="Longitudinal tire force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_3r.slip" valueReference="271" description="Transient longitudinal slip" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_3r.Fz" valueReference="272" description="Vertical tire load" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_3r.brake_torque" valueReference="273" description="Brake torque" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="energy.engine_work" valueReference="274" description="Work the engine delivered to the crank since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" displayUnit="kJ"/>
    </ScalarVariable>
    <ScalarVariable name="energy.external_work" valueReference="275" description="Work of external torque sources since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" displayUnit="kJ"/>
    </ScalarVariable>
    <ScalarVariable name="energy.kinetic" valueReference="276" description="Kinetic energy gained since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" displayUnit="kJ"/>
    </ScalarVariable>
    <ScalarVariable name="energy.clutch" valueReference="277" description="Energy dissipated in clutch slip and lock-up" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" displayUnit="kJ"/>
    </ScalarVariable>
    <ScalarVariable name="energy.gears" valueReference="278" description="Energy lost in gear meshes, differentials and their locks" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" displayUnit="kJ"/>
    </ScalarVariable>
    <ScalarVariable name="energy.tire_slip" valueReference="279" description="Energy dissipated in tire slip" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" displayUnit="kJ"/>
    </ScalarVariable>
    <ScalarVariable name="energy.rolling" valueReference="280" description="Energy lost to rolling resistance" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" displayUnit="kJ"/>
    </ScalarVariable>
    <ScalarVariable name="energy.air" valueReference="281" description="Energy lost to air drag" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" displayUnit="kJ"/>
    </ScalarVariable>
    <ScalarVariable name="energy.brakes" valueReference="282" description="Energy dissipated in the brakes" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" displayUnit="kJ"/>
    </ScalarVariable>
    <ScalarVariable name="energy.shafts" valueReference="283" description="Energy dissipated in shaft damping" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" displayUnit="kJ"/>
    </ScalarVariable>
    <ScalarVariable name="energy.grade" valueReference="284" description="Potential energy gained on the slope" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" displayUnit="kJ"/>
    </ScalarVariable>
    <ScalarVariable name="energy.stored" valueReference="285" description="Elastic energy stored in shafts, tires and stuck couplings (change since the start)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" displayUnit="kJ"/>
    </ScalarVariable>
    <ScalarVariable name="energy.balance" valueReference="286" description="Residual of the energy audit (engine + external work minus everything above)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" displayUnit="kJ"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
      <Unknown index="218" dependencies=""/>
      <Unknown index="219" dependencies=""/>
      <Unknown index="220" dependencies=""/>
      <Unknown index="221" dependencies=""/>
      <Unknown index="222" dependencies=""/>
      <Unknown index="223" dependencies=""/>
      <Unknown index="224" dependencies=""/>
      <Unknown index="225" dependencies=""/>
      <Unknown index="226" dependencies=""/>
      <Unknown index="227" dependencies=""/>
      <Unknown index="228" dependencies=""/>
      <Unknown index="229" dependencies=""/>
      <Unknown index="230" dependencies=""/>
      <Unknown index="231" dependencies=""/>
      <Unknown index="232" dependencies=""/>
      <Unknown index="233" dependencies=""/>
      <Unknown index="234" dependencies=""/>
      <Unknown index="235" dependencies=""/>
      <Unknown index="236" dependencies=""/>
      <Unknown index="237" dependencies=""/>
      <Unknown index="238" dependencies=""/>
      <Unknown index="239" dependencies=""/>
      <Unknown index="240" dependencies=""/>
      <Unknown index="241" dependencies=""/>
      <Unknown index="242" dependencies=""/>
      <Unknown index="243" dependencies=""/>
      <Unknown index="244" dependencies=""/>
      <Unknown index="245" dependencies=""/>
      <Unknown index="246" dependencies=""/>
      <Unknown index="247" dependencies=""/>
      <Unknown index="248" dependencies=""/>
      <Unknown index="249" dependencies=""/>
      <Unknown index="250" dependencies=""/>
      <Unknown index="251" dependencies=""/>
      <Unknown index="252" dependencies=""/>
      <Unknown index="253" dependencies=""/>
      <Unknown index="254" dependencies=""/>
      <Unknown index="255" dependencies=""/>
      <Unknown index="256" dependencies=""/>
      <Unknown index="257" dependencies=""/>
      <Unknown index="258" dependencies=""/>
      <Unknown index="259" dependencies=""/>
      <Unknown index="260" dependencies=""/>
      <Unknown index="261" dependencies=""/>
      <Unknown index="262" dependencies=""/>
      <Unknown index="263" dependencies=""/>
      <Unknown index="264" dependencies=""/>
      <Unknown index="265" dependencies=""/>
      <Unknown index="266" dependencies=""/>
      <Unknown index="267" dependencies=""/>
      <Unknown index="268" dependencies=""/>
      <Unknown index="269" dependencies=""/>
      <Unknown index="270" dependencies=""/>
      <Unknown index="271" dependencies=""/>
      <Unknown index="272" dependencies=""/>
      <Unknown index="273" dependencies=""/>
      <Unknown index="274" dependencies=""/>
      <Unknown index="275" dependencies=""/>
      <Unknown index="276" dependencies=""/>
      <Unknown index="277" dependencies=""/>
      <Unknown index="278" dependencies=""/>
      <Unknown index="279" dependencies=""/>
      <Unknown index="280" dependencies=""/>
      <Unknown index="281" dependencies=""/>
      <Unknown index="282" dependencies=""/>
      <Unknown index="283" dependencies=""/>
      <Unknown index="284" dependencies=""/>
      <Unknown index="285" dependencies=""/>
      <Unknown index="286" dependencies=""/>
      <Unknown index="287" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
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
      <Unknown index="218"/>
      <Unknown index="219"/>
      <Unknown index="220"/>
      <Unknown index="221"/>
      <Unknown index="222"/>
      <Unknown index="223"/>
      <Unknown index="224"/>
      <Unknown index="225"/>
      <Unknown index="226"/>
      <Unknown index="227"/>
      <Unknown index="228"/>
      <Unknown index="229"/>
      <Unknown index="230"/>
      <Unknown index="231"/>
      <Unknown index="232"/>
      <Unknown index="233"/>
      <Unknown index="234"/>
      <Unknown index="235"/>
      <Unknown index="236"/>
      <Unknown index="237"/>
      <Unknown index="238"/>
      <Unknown index="239"/>
      <Unknown index="240"/>
      <Unknown index="241"/>
      <Unknown index="242"/>
      <Unknown index="243"/>
      <Unknown index="244"/>
      <Unknown index="245"/>
      <Unknown index="246"/>
      <Unknown index="247"/>
      <Unknown index="248"/>
      <Unknown index="249"/>
      <Unknown index="250"/>
      <Unknown index="251"/>
      <Unknown index="252"/>
      <Unknown index="253"/>
      <Unknown index="254"/>
      <Unknown index="255"/>
      <Unknown index="256"/>
      <Unknown index="257"/>
      <Unknown index="258"/>
      <Unknown index="259"/>
      <Unknown index="260"/>
      <Unknown index="261"/>
      <Unknown index="262"/>
      <Unknown index="263"/>
      <Unknown index="264"/>
      <Unknown index="265"/>
      <Unknown index="266"/>
      <Unknown index="267"/>
      <Unknown index="268"/>
      <Unknown index="269"/>
      <Unknown index="270"/>
      <Unknown index="271"/>
      <Unknown index="272"/>
      <Unknown index="273"/>
      <Unknown index="274"/>
      <Unknown index="275"/>
      <Unknown index="276"/>
      <Unknown index="277"/>
      <Unknown index="278"/>
      <Unknown index="279"/>
      <Unknown index="280"/>
      <Unknown index="281"/>
      <Unknown index="282"/>
      <Unknown index="283"/>
      <Unknown index="284"/>
      <Unknown index="285"/>
      <Unknown index="286"/>
      <Unknown index="287"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
