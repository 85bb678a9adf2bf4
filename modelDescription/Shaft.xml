<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Shaft" guid="{0b0c3268-bf41-e696-c701-14a3bc5c5d8a}" description="Torsional shaft T = c·(φ_i + φ_1 − φ_2) + k·(ω_1 − ω_2) (Kučera &amp; Píštěk eq. 1), coupled for co-simulation: T is held over the next communication step" author="powertrain-fmu contributors" version="0.1.0" generationTool="powertrain-fmu 0.1.0" license="MIT" generationDateAndTime="1970-01-01T00:00:00Z" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Shaft" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
      <DisplayUnit name="kJ" factor="0.001"/>
      <DisplayUnit name="MJ" factor="1e-6"/>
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
    <ScalarVariable name="c" valueReference="0" description="Torsional stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0" max="10000000000" start="10000"/>
    </ScalarVariable>
    <ScalarVariable name="k" valueReference="1" description="Internal (viscous) damping" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" max="100000000" start="10"/>
    </ScalarVariable>
    <ScalarVariable name="phi_i" valueReference="2" description="Initial twist: the twist at which the shaft carries no torque is -phi_i" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="h_start" valueReference="3" description="Length of the first communication step: the torque at the start is held over it, so it is eq. 1 at the middle of that step with the ends turning at their start speeds (0: eq. 1 at the start instant); a first step of another length is made up for in the next torque" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" displayUnit="ms" min="0" max="1000" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="phi_1" valueReference="4" description="Angle of end 1" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="w_1" valueReference="5" description="Speed of end 1" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="rpm" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="phi_2" valueReference="6" description="Angle of end 2" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="w_2" valueReference="7" description="Speed of end 2" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="rpm" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="T" valueReference="8" description="Shaft torque, eq. 1, held over the next communication step: loads end 1, drives end 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="E_loss" valueReference="9" description="Energy the damping k has dissipated: the work of the damping part k·Δω of each torque held over a step against the twist over that step, up to the last input point" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" displayUnit="kJ"/>
    </ScalarVariable>
    <ScalarVariable name="k_hf" valueReference="10" description="Damping of the coupling&apos;s own modes: the torque adds k_hf·(Δω_n − Δω_(n−1)), which a steady motion does not feel and the coupling&apos;s 2.6-step mode does (0 between mass blocks; fmu-build sets it for a shaft cut next to a sub-assembly that solves shafts inside, docs/design.md)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" max="1000000" start="0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="9" dependencies=""/>
      <Unknown index="10" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="9"/>
      <Unknown index="10"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
