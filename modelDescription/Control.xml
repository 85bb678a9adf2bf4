<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Control" guid="{d5591a8d-62a6-b707-6af0-2453a9d0f70b}" description="Driver of the start-shift-stop run: throttle, clutch, gear and brake commands (Kučera &amp; Píštěk §4)" author="powertrain-fmu contributors" version="0.1.0" generationTool="powertrain-fmu 0.1.0" license="MIT" generationDateAndTime="1970-01-01T00:00:00Z" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Control" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
      <DisplayUnit name="%" factor="100"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
      <DisplayUnit name="kN.m" factor="0.001"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="km/h" factor="3.6"/>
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
  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="start_delay" valueReference="0" description="Time standing still (clutch open, lowest gear) before moving off" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="1000000" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="launch_time" valueReference="1" description="Clutch closing time when moving off" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="1000" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="launch_throttle" valueReference="2" description="Throttle while the clutch closes at moving off" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" displayUnit="%" min="0" max="1" start="0.6"/>
    </ScalarVariable>
    <ScalarVariable name="drive_throttle" valueReference="3" description="Throttle while driving between shifts" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" displayUnit="%" min="0" max="1" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="upshift_speed" valueReference="4" description="Engine speed at which the next gear is selected" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0" max="10000" start="188.49555921538757"/>
    </ScalarVariable>
    <ScalarVariable name="shift_open_time" valueReference="5" description="Clutch opening time at a shift, from the torque reversal (in neutral)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="100" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="shift_change_time" valueReference="6" description="Gear change time (neutral, clutch open)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="100" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="shift_close_time" valueReference="7" description="Clutch closing time after a shift (then the drive throttle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="100" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="brake_engine_speed" valueReference="8" description="Engine speed in top gear at which the run ends by braking" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0" max="10000" start="198.96753472735355"/>
    </ScalarVariable>
    <ScalarVariable name="brake_vehicle_speed" valueReference="9" description="Vehicle speed in top gear at which the run ends by braking" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" displayUnit="km/h" min="0" max="1000" start="23.61111111111111"/>
    </ScalarVariable>
    <ScalarVariable name="brake_clutch_open_time" valueReference="10" description="Clutch opening time when the braking starts" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="100" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="brake_ramp_time" valueReference="11" description="Time over which the brake rises to its level" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="100" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="brake_level" valueReference="12" description="Brake demand (fraction of the maximum clamp force) when stopping and holding, and standing before the launch (hill hold)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" displayUnit="%" min="0" max="1" start="0.6"/>
    </ScalarVariable>
    <ScalarVariable name="n_gears" valueReference="13" description="Number of forward gears used (an integer): shifts go 1, 2, ..., n_gears" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="32" start="7"/>
    </ScalarVariable>
    <ScalarVariable name="standstill_speed" valueReference="14" description="Vehicle speed below which the vehicle counts as stopped (then the brakes hold)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" displayUnit="km/h" min="0" max="10" start="0.005"/>
    </ScalarVariable>
    <ScalarVariable name="stop_release_speed" valueReference="15" description="Speed below which the brake demand eases off towards stop_brake_level for a stop without a jerk (0: no easing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" displayUnit="km/h" min="0" max="100" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="stop_brake_level" valueReference="16" description="Brake demand at the moment of standstill when easing off" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" displayUnit="%" min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="throttle_rise_time" valueReference="17" description="Time the throttle takes to rise from 0 to 1 after the launch and after each shift (a pedal, not a step, which would excite the driveline&apos;s shuffle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="100" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="upshift_pull_time" valueReference="18" description="Time the clutch must have been locked at the drive throttle before an upshift" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="1000" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="lock_slip_speed" valueReference="19" description="Clutch slip speed up to which the clutch counts as locked" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0" max="1000" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="shift_unload_time" valueReference="20" description="Time the throttle takes to fall from 1 to 0 at the start of a shift, the clutch kept closed; the gear comes out (then the clutch opens) once the clutch torque has reversed, at the latest this time after the throttle reached 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="100" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="launch_hold_speed" valueReference="21" description="Engine speed below which the clutch closes more slowly when moving off, and stops closing at launch_open_speed (0: the clutch closes on schedule whatever the engine does)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0" max="10000" start="62.83185307179586"/>
    </ScalarVariable>
    <ScalarVariable name="launch_open_speed" valueReference="22" description="Engine speed below which the clutch opens again when moving off, ten times as fast as it closes on schedule from 100 rpm below (the driver keeps the engine from stalling)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0" max="10000" start="52.35987755982988"/>
    </ScalarVariable>
    <ScalarVariable name="internal_step" valueReference="23" description="Update period: a communication step is cut into equal substeps no longer than this and the controller is updated at the end of each" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" displayUnit="ms" min="1e-7" max="1" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="w_engine" valueReference="24" description="Engine speed" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="rpm" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="v_vehicle" valueReference="25" description="Vehicle speed" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="km/h" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="clutch_slip" valueReference="26" description="Clutch slip speed, engine side minus disc side (0: locked)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="rpm" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="clutch_torque" valueReference="27" description="Torque the clutch transmits to the gearbox (negative when the gearbox drives the engine)" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="brake_torque" valueReference="28" description="Sum of the wheels&apos; brake torques, positive against forward rotation (negative while the brakes hold the vehicle against rolling back)" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="throttle" valueReference="29" description="Throttle command 0..1" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="clutch" valueReference="30" description="Clutch engagement command 0 (open)..1 (closed)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="gear" valueReference="31" description="Gear command (integer): 0 neutral, 1..n_gears" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="brake" valueReference="32" description="Brake command 0..1 (fraction of the maximum clamp force)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="phase" valueReference="33" description="Control phase: 0 stand, 1 launch, 2 drive, 3 shift-open, 4 shift-change, 5 shift-close, 6 brake, 7 hold" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="30" dependencies=""/>
      <Unknown index="31" dependencies=""/>
      <Unknown index="32" dependencies=""/>
      <Unknown index="33" dependencies=""/>
      <Unknown index="34" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
