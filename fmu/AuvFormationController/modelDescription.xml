<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="AuvFormationController" guid="{e8d62120-597f-7b7e-6ab2-3fe2c7dff4c9}" description="Distributed MPC of an AUV formation (leader–follower, adaptive prediction window, MLoTFWA optimizer) with moving-obstacle avoidance" author="auv-formation contributors" version="0.1.0" copyright="auv-formation contributors" license="MIT OR Apache-2.0" generationTool="auv_formation 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="AuvFormationController" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="deg">
      <BaseUnit rad="1" factor="0.017453292519943295"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Warnings (fmi2Warning)"/>
    <Category name="logStatusError" description="Errors (fmi2Error), always reported"/>
    <Category name="logStatusFatal" description="Fatal errors (fmi2Fatal), always reported"/>
    <Category name="logCalls" description="Every FMI function call (debug)"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="400.0" stepSize="0.5"/>
  <ModelVariables>
    <ScalarVariable name="scenario" valueReference="0" description="Scenario file (TOML); relative paths are resolved in the FMU&apos;s resources/" causality="parameter" variability="fixed">
      <String start="paper.toml"/>
    </ScalarVariable>
    <ScalarVariable name="seed" valueReference="1" description="Master seed of the optimizers&apos; streams (−1: the scenario&apos;s)" causality="parameter" variability="fixed">
      <Integer min="-1" max="2147483647" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="optimizer" valueReference="2" description="Optimizer: mlotfwa, fwa, lotfwa, pso or gwo (empty: the scenario&apos;s)" causality="parameter" variability="fixed">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="window" valueReference="3" description="Prediction window: `adaptive`, a fixed P in 1..12, or empty (the scenario&apos;s)" causality="parameter" variability="fixed">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="threads" valueReference="4" description="Threads for the agents&apos; solves (0: the scenario&apos;s; results are identical)" causality="parameter" variability="fixed">
      <Integer min="0" max="64" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="duration" valueReference="5" description="Run length reported in run.duration/run.steps (0: the scenario&apos;s)" causality="parameter" variability="fixed">
      <Real unit="s" min="0.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="weights.g1" valueReference="6" description="Danger-zone avoidance gain g1 (negative: the scenario&apos;s)" causality="parameter" variability="fixed">
      <Real unit="1" min="-1.0" max="1000000.0" start="-1.0"/>
    </ScalarVariable>
    <ScalarVariable name="weights.g2" valueReference="7" description="Warning-zone avoidance gain g2 (negative: the scenario&apos;s)" causality="parameter" variability="fixed">
      <Real unit="1" min="-1.0" max="1000000.0" start="-1.0"/>
    </ScalarVariable>
    <ScalarVariable name="vehicles.count" valueReference="8" description="Vehicles in the scenario (blocks auv[1..count] are in use)" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="run.control_period" valueReference="9" description="Control period T: the controller samples at k·T" causality="output" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="run.duration" valueReference="10" description="Run length of the scenario (or of `duration`)" causality="output" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="run.steps" valueReference="11" description="Control periods of the run, round(duration / T)" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="mission.complete" valueReference="12" description="From the plant: the run ends at the goal (the final record then keeps the agents&apos; last observation, as simulate)" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="auv[1].position.x" valueReference="13" description="Position x (earth frame, toward the goal&apos;s x) (measured)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[1].position.y" valueReference="14" description="Position y (earth frame) (measured)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[1].position.z" valueReference="15" description="Position z (earth frame, up; depth is negative) (measured)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[1].attitude.pitch" valueReference="16" description="Pitch angle θ (measured)" causality="input" variability="continuous">
      <Real unit="rad" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[1].attitude.yaw" valueReference="17" description="Yaw angle ψ (from +x toward +y) (measured)" causality="input" variability="continuous">
      <Real unit="rad" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[1].velocity.u" valueReference="18" description="Surge velocity u (body frame) (measured)" causality="input" variability="continuous">
      <Real unit="m/s" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[1].velocity.v" valueReference="19" description="Sway velocity v (body frame) (measured)" causality="input" variability="continuous">
      <Real unit="m/s" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[1].velocity.w" valueReference="20" description="Heave velocity w (body frame) (measured)" causality="input" variability="continuous">
      <Real unit="m/s" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[1].velocity.q" valueReference="21" description="Pitch rate q (measured)" causality="input" variability="continuous">
      <Real unit="rad/s" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[1].velocity.r" valueReference="22" description="Yaw rate r (measured)" causality="input" variability="continuous">
      <Real unit="rad/s" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[1].sonar.count" valueReference="23" description="Sonar contacts in use (slots sonar[1..count])" causality="input" variability="discrete">
      <Integer min="0" max="12" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[1].sonar[1].x" valueReference="24" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[1].sonar[1].y" valueReference="25" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[1].sonar[1].z" valueReference="26" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[1].sonar[1].radius" valueReference="27" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[1].sonar[2].x" valueReference="28" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[1].sonar[2].y" valueReference="29" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[1].sonar[2].z" valueReference="30" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[1].sonar[2].radius" valueReference="31" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[1].sonar[3].x" valueReference="32" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[1].sonar[3].y" valueReference="33" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[1].sonar[3].z" valueReference="34" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[1].sonar[3].radius" valueReference="35" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[1].sonar[4].x" valueReference="36" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[1].sonar[4].y" valueReference="37" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[1].sonar[4].z" valueReference="38" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[1].sonar[4].radius" valueReference="39" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[1].sonar[5].x" valueReference="40" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[1].sonar[5].y" valueReference="41" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[1].sonar[5].z" valueReference="42" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[1].sonar[5].radius" valueReference="43" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[1].sonar[6].x" valueReference="44" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[1].sonar[6].y" valueReference="45" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[1].sonar[6].z" valueReference="46" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[1].sonar[6].radius" valueReference="47" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[1].sonar[7].x" valueReference="48" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[1].sonar[7].y" valueReference="49" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[1].sonar[7].z" valueReference="50" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[1].sonar[7].radius" valueReference="51" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[1].sonar[8].x" valueReference="52" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[1].sonar[8].y" valueReference="53" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[1].sonar[8].z" valueReference="54" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[1].sonar[8].radius" valueReference="55" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[1].sonar[9].x" valueReference="56" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[1].sonar[9].y" valueReference="57" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[1].sonar[9].z" valueReference="58" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[1].sonar[9].radius" valueReference="59" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[1].sonar[10].x" valueReference="60" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[1].sonar[10].y" valueReference="61" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[1].sonar[10].z" valueReference="62" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[1].sonar[10].radius" valueReference="63" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[1].sonar[11].x" valueReference="64" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[1].sonar[11].y" valueReference="65" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[1].sonar[11].z" valueReference="66" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[1].sonar[11].radius" valueReference="67" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[1].sonar[12].x" valueReference="68" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[1].sonar[12].y" valueReference="69" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[1].sonar[12].z" valueReference="70" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[1].sonar[12].radius" valueReference="71" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[2].position.x" valueReference="72" description="Position x (earth frame, toward the goal&apos;s x) (measured)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[2].position.y" valueReference="73" description="Position y (earth frame) (measured)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[2].position.z" valueReference="74" description="Position z (earth frame, up; depth is negative) (measured)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[2].attitude.pitch" valueReference="75" description="Pitch angle θ (measured)" causality="input" variability="continuous">
      <Real unit="rad" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[2].attitude.yaw" valueReference="76" description="Yaw angle ψ (from +x toward +y) (measured)" causality="input" variability="continuous">
      <Real unit="rad" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[2].velocity.u" valueReference="77" description="Surge velocity u (body frame) (measured)" causality="input" variability="continuous">
      <Real unit="m/s" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[2].velocity.v" valueReference="78" description="Sway velocity v (body frame) (measured)" causality="input" variability="continuous">
      <Real unit="m/s" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[2].velocity.w" valueReference="79" description="Heave velocity w (body frame) (measured)" causality="input" variability="continuous">
      <Real unit="m/s" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[2].velocity.q" valueReference="80" description="Pitch rate q (measured)" causality="input" variability="continuous">
      <Real unit="rad/s" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[2].velocity.r" valueReference="81" description="Yaw rate r (measured)" causality="input" variability="continuous">
      <Real unit="rad/s" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[2].sonar.count" valueReference="82" description="Sonar contacts in use (slots sonar[1..count])" causality="input" variability="discrete">
      <Integer min="0" max="12" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[2].sonar[1].x" valueReference="83" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[2].sonar[1].y" valueReference="84" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[2].sonar[1].z" valueReference="85" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[2].sonar[1].radius" valueReference="86" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[2].sonar[2].x" valueReference="87" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[2].sonar[2].y" valueReference="88" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[2].sonar[2].z" valueReference="89" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[2].sonar[2].radius" valueReference="90" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[2].sonar[3].x" valueReference="91" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[2].sonar[3].y" valueReference="92" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[2].sonar[3].z" valueReference="93" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[2].sonar[3].radius" valueReference="94" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[2].sonar[4].x" valueReference="95" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[2].sonar[4].y" valueReference="96" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[2].sonar[4].z" valueReference="97" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[2].sonar[4].radius" valueReference="98" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[2].sonar[5].x" valueReference="99" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[2].sonar[5].y" valueReference="100" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[2].sonar[5].z" valueReference="101" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[2].sonar[5].radius" valueReference="102" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[2].sonar[6].x" valueReference="103" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[2].sonar[6].y" valueReference="104" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[2].sonar[6].z" valueReference="105" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[2].sonar[6].radius" valueReference="106" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[2].sonar[7].x" valueReference="107" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[2].sonar[7].y" valueReference="108" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[2].sonar[7].z" valueReference="109" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[2].sonar[7].radius" valueReference="110" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[2].sonar[8].x" valueReference="111" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[2].sonar[8].y" valueReference="112" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[2].sonar[8].z" valueReference="113" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[2].sonar[8].radius" valueReference="114" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[2].sonar[9].x" valueReference="115" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[2].sonar[9].y" valueReference="116" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[2].sonar[9].z" valueReference="117" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[2].sonar[9].radius" valueReference="118" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[2].sonar[10].x" valueReference="119" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[2].sonar[10].y" valueReference="120" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[2].sonar[10].z" valueReference="121" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[2].sonar[10].radius" valueReference="122" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[2].sonar[11].x" valueReference="123" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[2].sonar[11].y" valueReference="124" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[2].sonar[11].z" valueReference="125" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[2].sonar[11].radius" valueReference="126" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[2].sonar[12].x" valueReference="127" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[2].sonar[12].y" valueReference="128" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[2].sonar[12].z" valueReference="129" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[2].sonar[12].radius" valueReference="130" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[3].position.x" valueReference="131" description="Position x (earth frame, toward the goal&apos;s x) (measured)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[3].position.y" valueReference="132" description="Position y (earth frame) (measured)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[3].position.z" valueReference="133" description="Position z (earth frame, up; depth is negative) (measured)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[3].attitude.pitch" valueReference="134" description="Pitch angle θ (measured)" causality="input" variability="continuous">
      <Real unit="rad" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[3].attitude.yaw" valueReference="135" description="Yaw angle ψ (from +x toward +y) (measured)" causality="input" variability="continuous">
      <Real unit="rad" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[3].velocity.u" valueReference="136" description="Surge velocity u (body frame) (measured)" causality="input" variability="continuous">
      <Real unit="m/s" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[3].velocity.v" valueReference="137" description="Sway velocity v (body frame) (measured)" causality="input" variability="continuous">
      <Real unit="m/s" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[3].velocity.w" valueReference="138" description="Heave velocity w (body frame) (measured)" causality="input" variability="continuous">
      <Real unit="m/s" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[3].velocity.q" valueReference="139" description="Pitch rate q (measured)" causality="input" variability="continuous">
      <Real unit="rad/s" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[3].velocity.r" valueReference="140" description="Yaw rate r (measured)" causality="input" variability="continuous">
      <Real unit="rad/s" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[3].sonar.count" valueReference="141" description="Sonar contacts in use (slots sonar[1..count])" causality="input" variability="discrete">
      <Integer min="0" max="12" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[3].sonar[1].x" valueReference="142" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[3].sonar[1].y" valueReference="143" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[3].sonar[1].z" valueReference="144" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[3].sonar[1].radius" valueReference="145" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[3].sonar[2].x" valueReference="146" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[3].sonar[2].y" valueReference="147" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[3].sonar[2].z" valueReference="148" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[3].sonar[2].radius" valueReference="149" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[3].sonar[3].x" valueReference="150" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[3].sonar[3].y" valueReference="151" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[3].sonar[3].z" valueReference="152" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[3].sonar[3].radius" valueReference="153" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[3].sonar[4].x" valueReference="154" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[3].sonar[4].y" valueReference="155" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[3].sonar[4].z" valueReference="156" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[3].sonar[4].radius" valueReference="157" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[3].sonar[5].x" valueReference="158" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[3].sonar[5].y" valueReference="159" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[3].sonar[5].z" valueReference="160" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[3].sonar[5].radius" valueReference="161" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[3].sonar[6].x" valueReference="162" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[3].sonar[6].y" valueReference="163" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[3].sonar[6].z" valueReference="164" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[3].sonar[6].radius" valueReference="165" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[3].sonar[7].x" valueReference="166" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[3].sonar[7].y" valueReference="167" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[3].sonar[7].z" valueReference="168" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[3].sonar[7].radius" valueReference="169" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[3].sonar[8].x" valueReference="170" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[3].sonar[8].y" valueReference="171" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[3].sonar[8].z" valueReference="172" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[3].sonar[8].radius" valueReference="173" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[3].sonar[9].x" valueReference="174" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[3].sonar[9].y" valueReference="175" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[3].sonar[9].z" valueReference="176" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[3].sonar[9].radius" valueReference="177" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[3].sonar[10].x" valueReference="178" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[3].sonar[10].y" valueReference="179" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[3].sonar[10].z" valueReference="180" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[3].sonar[10].radius" valueReference="181" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[3].sonar[11].x" valueReference="182" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[3].sonar[11].y" valueReference="183" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[3].sonar[11].z" valueReference="184" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[3].sonar[11].radius" valueReference="185" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[3].sonar[12].x" valueReference="186" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[3].sonar[12].y" valueReference="187" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[3].sonar[12].z" valueReference="188" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[3].sonar[12].radius" valueReference="189" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[4].position.x" valueReference="190" description="Position x (earth frame, toward the goal&apos;s x) (measured)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[4].position.y" valueReference="191" description="Position y (earth frame) (measured)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[4].position.z" valueReference="192" description="Position z (earth frame, up; depth is negative) (measured)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[4].attitude.pitch" valueReference="193" description="Pitch angle θ (measured)" causality="input" variability="continuous">
      <Real unit="rad" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[4].attitude.yaw" valueReference="194" description="Yaw angle ψ (from +x toward +y) (measured)" causality="input" variability="continuous">
      <Real unit="rad" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[4].velocity.u" valueReference="195" description="Surge velocity u (body frame) (measured)" causality="input" variability="continuous">
      <Real unit="m/s" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[4].velocity.v" valueReference="196" description="Sway velocity v (body frame) (measured)" causality="input" variability="continuous">
      <Real unit="m/s" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[4].velocity.w" valueReference="197" description="Heave velocity w (body frame) (measured)" causality="input" variability="continuous">
      <Real unit="m/s" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[4].velocity.q" valueReference="198" description="Pitch rate q (measured)" causality="input" variability="continuous">
      <Real unit="rad/s" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[4].velocity.r" valueReference="199" description="Yaw rate r (measured)" causality="input" variability="continuous">
      <Real unit="rad/s" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[4].sonar.count" valueReference="200" description="Sonar contacts in use (slots sonar[1..count])" causality="input" variability="discrete">
      <Integer min="0" max="12" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[4].sonar[1].x" valueReference="201" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[4].sonar[1].y" valueReference="202" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[4].sonar[1].z" valueReference="203" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[4].sonar[1].radius" valueReference="204" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[4].sonar[2].x" valueReference="205" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[4].sonar[2].y" valueReference="206" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[4].sonar[2].z" valueReference="207" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[4].sonar[2].radius" valueReference="208" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[4].sonar[3].x" valueReference="209" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[4].sonar[3].y" valueReference="210" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[4].sonar[3].z" valueReference="211" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[4].sonar[3].radius" valueReference="212" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[4].sonar[4].x" valueReference="213" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[4].sonar[4].y" valueReference="214" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[4].sonar[4].z" valueReference="215" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[4].sonar[4].radius" valueReference="216" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[4].sonar[5].x" valueReference="217" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[4].sonar[5].y" valueReference="218" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[4].sonar[5].z" valueReference="219" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[4].sonar[5].radius" valueReference="220" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[4].sonar[6].x" valueReference="221" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[4].sonar[6].y" valueReference="222" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[4].sonar[6].z" valueReference="223" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[4].sonar[6].radius" valueReference="224" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[4].sonar[7].x" valueReference="225" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[4].sonar[7].y" valueReference="226" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[4].sonar[7].z" valueReference="227" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[4].sonar[7].radius" valueReference="228" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[4].sonar[8].x" valueReference="229" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[4].sonar[8].y" valueReference="230" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[4].sonar[8].z" valueReference="231" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[4].sonar[8].radius" valueReference="232" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[4].sonar[9].x" valueReference="233" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[4].sonar[9].y" valueReference="234" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[4].sonar[9].z" valueReference="235" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[4].sonar[9].radius" valueReference="236" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[4].sonar[10].x" valueReference="237" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[4].sonar[10].y" valueReference="238" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[4].sonar[10].z" valueReference="239" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[4].sonar[10].radius" valueReference="240" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[4].sonar[11].x" valueReference="241" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[4].sonar[11].y" valueReference="242" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[4].sonar[11].z" valueReference="243" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[4].sonar[11].radius" valueReference="244" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[4].sonar[12].x" valueReference="245" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[4].sonar[12].y" valueReference="246" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[4].sonar[12].z" valueReference="247" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[4].sonar[12].radius" valueReference="248" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[5].position.x" valueReference="249" description="Position x (earth frame, toward the goal&apos;s x) (measured)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[5].position.y" valueReference="250" description="Position y (earth frame) (measured)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[5].position.z" valueReference="251" description="Position z (earth frame, up; depth is negative) (measured)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[5].attitude.pitch" valueReference="252" description="Pitch angle θ (measured)" causality="input" variability="continuous">
      <Real unit="rad" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[5].attitude.yaw" valueReference="253" description="Yaw angle ψ (from +x toward +y) (measured)" causality="input" variability="continuous">
      <Real unit="rad" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[5].velocity.u" valueReference="254" description="Surge velocity u (body frame) (measured)" causality="input" variability="continuous">
      <Real unit="m/s" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[5].velocity.v" valueReference="255" description="Sway velocity v (body frame) (measured)" causality="input" variability="continuous">
      <Real unit="m/s" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[5].velocity.w" valueReference="256" description="Heave velocity w (body frame) (measured)" causality="input" variability="continuous">
      <Real unit="m/s" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[5].velocity.q" valueReference="257" description="Pitch rate q (measured)" causality="input" variability="continuous">
      <Real unit="rad/s" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[5].velocity.r" valueReference="258" description="Yaw rate r (measured)" causality="input" variability="continuous">
      <Real unit="rad/s" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[5].sonar.count" valueReference="259" description="Sonar contacts in use (slots sonar[1..count])" causality="input" variability="discrete">
      <Integer min="0" max="12" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[5].sonar[1].x" valueReference="260" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[5].sonar[1].y" valueReference="261" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[5].sonar[1].z" valueReference="262" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[5].sonar[1].radius" valueReference="263" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[5].sonar[2].x" valueReference="264" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[5].sonar[2].y" valueReference="265" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[5].sonar[2].z" valueReference="266" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[5].sonar[2].radius" valueReference="267" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[5].sonar[3].x" valueReference="268" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[5].sonar[3].y" valueReference="269" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[5].sonar[3].z" valueReference="270" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[5].sonar[3].radius" valueReference="271" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[5].sonar[4].x" valueReference="272" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[5].sonar[4].y" valueReference="273" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[5].sonar[4].z" valueReference="274" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[5].sonar[4].radius" valueReference="275" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[5].sonar[5].x" valueReference="276" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[5].sonar[5].y" valueReference="277" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[5].sonar[5].z" valueReference="278" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[5].sonar[5].radius" valueReference="279" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[5].sonar[6].x" valueReference="280" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[5].sonar[6].y" valueReference="281" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[5].sonar[6].z" valueReference="282" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[5].sonar[6].radius" valueReference="283" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[5].sonar[7].x" valueReference="284" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[5].sonar[7].y" valueReference="285" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[5].sonar[7].z" valueReference="286" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[5].sonar[7].radius" valueReference="287" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[5].sonar[8].x" valueReference="288" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[5].sonar[8].y" valueReference="289" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[5].sonar[8].z" valueReference="290" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[5].sonar[8].radius" valueReference="291" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[5].sonar[9].x" valueReference="292" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[5].sonar[9].y" valueReference="293" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[5].sonar[9].z" valueReference="294" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[5].sonar[9].radius" valueReference="295" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[5].sonar[10].x" valueReference="296" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[5].sonar[10].y" valueReference="297" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[5].sonar[10].z" valueReference="298" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[5].sonar[10].radius" valueReference="299" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[5].sonar[11].x" valueReference="300" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[5].sonar[11].y" valueReference="301" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[5].sonar[11].z" valueReference="302" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[5].sonar[11].radius" valueReference="303" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[5].sonar[12].x" valueReference="304" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[5].sonar[12].y" valueReference="305" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[5].sonar[12].z" valueReference="306" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[5].sonar[12].radius" valueReference="307" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[6].position.x" valueReference="308" description="Position x (earth frame, toward the goal&apos;s x) (measured)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[6].position.y" valueReference="309" description="Position y (earth frame) (measured)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[6].position.z" valueReference="310" description="Position z (earth frame, up; depth is negative) (measured)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[6].attitude.pitch" valueReference="311" description="Pitch angle θ (measured)" causality="input" variability="continuous">
      <Real unit="rad" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[6].attitude.yaw" valueReference="312" description="Yaw angle ψ (from +x toward +y) (measured)" causality="input" variability="continuous">
      <Real unit="rad" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[6].velocity.u" valueReference="313" description="Surge velocity u (body frame) (measured)" causality="input" variability="continuous">
      <Real unit="m/s" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[6].velocity.v" valueReference="314" description="Sway velocity v (body frame) (measured)" causality="input" variability="continuous">
      <Real unit="m/s" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[6].velocity.w" valueReference="315" description="Heave velocity w (body frame) (measured)" causality="input" variability="continuous">
      <Real unit="m/s" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[6].velocity.q" valueReference="316" description="Pitch rate q (measured)" causality="input" variability="continuous">
      <Real unit="rad/s" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[6].velocity.r" valueReference="317" description="Yaw rate r (measured)" causality="input" variability="continuous">
      <Real unit="rad/s" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[6].sonar.count" valueReference="318" description="Sonar contacts in use (slots sonar[1..count])" causality="input" variability="discrete">
      <Integer min="0" max="12" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[6].sonar[1].x" valueReference="319" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[6].sonar[1].y" valueReference="320" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[6].sonar[1].z" valueReference="321" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[6].sonar[1].radius" valueReference="322" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[6].sonar[2].x" valueReference="323" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[6].sonar[2].y" valueReference="324" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[6].sonar[2].z" valueReference="325" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[6].sonar[2].radius" valueReference="326" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[6].sonar[3].x" valueReference="327" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[6].sonar[3].y" valueReference="328" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[6].sonar[3].z" valueReference="329" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[6].sonar[3].radius" valueReference="330" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[6].sonar[4].x" valueReference="331" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[6].sonar[4].y" valueReference="332" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[6].sonar[4].z" valueReference="333" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[6].sonar[4].radius" valueReference="334" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[6].sonar[5].x" valueReference="335" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[6].sonar[5].y" valueReference="336" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[6].sonar[5].z" valueReference="337" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[6].sonar[5].radius" valueReference="338" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[6].sonar[6].x" valueReference="339" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[6].sonar[6].y" valueReference="340" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[6].sonar[6].z" valueReference="341" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[6].sonar[6].radius" valueReference="342" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[6].sonar[7].x" valueReference="343" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[6].sonar[7].y" valueReference="344" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[6].sonar[7].z" valueReference="345" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[6].sonar[7].radius" valueReference="346" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[6].sonar[8].x" valueReference="347" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[6].sonar[8].y" valueReference="348" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[6].sonar[8].z" valueReference="349" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[6].sonar[8].radius" valueReference="350" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[6].sonar[9].x" valueReference="351" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[6].sonar[9].y" valueReference="352" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[6].sonar[9].z" valueReference="353" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[6].sonar[9].radius" valueReference="354" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[6].sonar[10].x" valueReference="355" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[6].sonar[10].y" valueReference="356" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[6].sonar[10].z" valueReference="357" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[6].sonar[10].radius" valueReference="358" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[6].sonar[11].x" valueReference="359" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[6].sonar[11].y" valueReference="360" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[6].sonar[11].z" valueReference="361" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[6].sonar[11].radius" valueReference="362" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[6].sonar[12].x" valueReference="363" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[6].sonar[12].y" valueReference="364" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[6].sonar[12].z" valueReference="365" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[6].sonar[12].radius" valueReference="366" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[7].position.x" valueReference="367" description="Position x (earth frame, toward the goal&apos;s x) (measured)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[7].position.y" valueReference="368" description="Position y (earth frame) (measured)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[7].position.z" valueReference="369" description="Position z (earth frame, up; depth is negative) (measured)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[7].attitude.pitch" valueReference="370" description="Pitch angle θ (measured)" causality="input" variability="continuous">
      <Real unit="rad" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[7].attitude.yaw" valueReference="371" description="Yaw angle ψ (from +x toward +y) (measured)" causality="input" variability="continuous">
      <Real unit="rad" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[7].velocity.u" valueReference="372" description="Surge velocity u (body frame) (measured)" causality="input" variability="continuous">
      <Real unit="m/s" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[7].velocity.v" valueReference="373" description="Sway velocity v (body frame) (measured)" causality="input" variability="continuous">
      <Real unit="m/s" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[7].velocity.w" valueReference="374" description="Heave velocity w (body frame) (measured)" causality="input" variability="continuous">
      <Real unit="m/s" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[7].velocity.q" valueReference="375" description="Pitch rate q (measured)" causality="input" variability="continuous">
      <Real unit="rad/s" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[7].velocity.r" valueReference="376" description="Yaw rate r (measured)" causality="input" variability="continuous">
      <Real unit="rad/s" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[7].sonar.count" valueReference="377" description="Sonar contacts in use (slots sonar[1..count])" causality="input" variability="discrete">
      <Integer min="0" max="12" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[7].sonar[1].x" valueReference="378" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[7].sonar[1].y" valueReference="379" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[7].sonar[1].z" valueReference="380" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[7].sonar[1].radius" valueReference="381" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[7].sonar[2].x" valueReference="382" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[7].sonar[2].y" valueReference="383" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[7].sonar[2].z" valueReference="384" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[7].sonar[2].radius" valueReference="385" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[7].sonar[3].x" valueReference="386" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[7].sonar[3].y" valueReference="387" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[7].sonar[3].z" valueReference="388" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[7].sonar[3].radius" valueReference="389" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[7].sonar[4].x" valueReference="390" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[7].sonar[4].y" valueReference="391" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[7].sonar[4].z" valueReference="392" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[7].sonar[4].radius" valueReference="393" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[7].sonar[5].x" valueReference="394" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[7].sonar[5].y" valueReference="395" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[7].sonar[5].z" valueReference="396" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[7].sonar[5].radius" valueReference="397" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[7].sonar[6].x" valueReference="398" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[7].sonar[6].y" valueReference="399" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[7].sonar[6].z" valueReference="400" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[7].sonar[6].radius" valueReference="401" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[7].sonar[7].x" valueReference="402" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[7].sonar[7].y" valueReference="403" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[7].sonar[7].z" valueReference="404" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[7].sonar[7].radius" valueReference="405" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[7].sonar[8].x" valueReference="406" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[7].sonar[8].y" valueReference="407" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[7].sonar[8].z" valueReference="408" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[7].sonar[8].radius" valueReference="409" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[7].sonar[9].x" valueReference="410" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[7].sonar[9].y" valueReference="411" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[7].sonar[9].z" valueReference="412" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[7].sonar[9].radius" valueReference="413" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[7].sonar[10].x" valueReference="414" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[7].sonar[10].y" valueReference="415" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[7].sonar[10].z" valueReference="416" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[7].sonar[10].radius" valueReference="417" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[7].sonar[11].x" valueReference="418" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[7].sonar[11].y" valueReference="419" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[7].sonar[11].z" valueReference="420" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[7].sonar[11].radius" valueReference="421" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[7].sonar[12].x" valueReference="422" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[7].sonar[12].y" valueReference="423" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[7].sonar[12].z" valueReference="424" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[7].sonar[12].radius" valueReference="425" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[8].position.x" valueReference="426" description="Position x (earth frame, toward the goal&apos;s x) (measured)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[8].position.y" valueReference="427" description="Position y (earth frame) (measured)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[8].position.z" valueReference="428" description="Position z (earth frame, up; depth is negative) (measured)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[8].attitude.pitch" valueReference="429" description="Pitch angle θ (measured)" causality="input" variability="continuous">
      <Real unit="rad" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[8].attitude.yaw" valueReference="430" description="Yaw angle ψ (from +x toward +y) (measured)" causality="input" variability="continuous">
      <Real unit="rad" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[8].velocity.u" valueReference="431" description="Surge velocity u (body frame) (measured)" causality="input" variability="continuous">
      <Real unit="m/s" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[8].velocity.v" valueReference="432" description="Sway velocity v (body frame) (measured)" causality="input" variability="continuous">
      <Real unit="m/s" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[8].velocity.w" valueReference="433" description="Heave velocity w (body frame) (measured)" causality="input" variability="continuous">
      <Real unit="m/s" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[8].velocity.q" valueReference="434" description="Pitch rate q (measured)" causality="input" variability="continuous">
      <Real unit="rad/s" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[8].velocity.r" valueReference="435" description="Yaw rate r (measured)" causality="input" variability="continuous">
      <Real unit="rad/s" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[8].sonar.count" valueReference="436" description="Sonar contacts in use (slots sonar[1..count])" causality="input" variability="discrete">
      <Integer min="0" max="12" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[8].sonar[1].x" valueReference="437" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[8].sonar[1].y" valueReference="438" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[8].sonar[1].z" valueReference="439" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[8].sonar[1].radius" valueReference="440" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[8].sonar[2].x" valueReference="441" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[8].sonar[2].y" valueReference="442" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[8].sonar[2].z" valueReference="443" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[8].sonar[2].radius" valueReference="444" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[8].sonar[3].x" valueReference="445" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[8].sonar[3].y" valueReference="446" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[8].sonar[3].z" valueReference="447" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[8].sonar[3].radius" valueReference="448" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[8].sonar[4].x" valueReference="449" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[8].sonar[4].y" valueReference="450" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[8].sonar[4].z" valueReference="451" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[8].sonar[4].radius" valueReference="452" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[8].sonar[5].x" valueReference="453" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[8].sonar[5].y" valueReference="454" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[8].sonar[5].z" valueReference="455" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[8].sonar[5].radius" valueReference="456" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[8].sonar[6].x" valueReference="457" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[8].sonar[6].y" valueReference="458" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[8].sonar[6].z" valueReference="459" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[8].sonar[6].radius" valueReference="460" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[8].sonar[7].x" valueReference="461" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[8].sonar[7].y" valueReference="462" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[8].sonar[7].z" valueReference="463" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[8].sonar[7].radius" valueReference="464" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[8].sonar[8].x" valueReference="465" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[8].sonar[8].y" valueReference="466" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[8].sonar[8].z" valueReference="467" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[8].sonar[8].radius" valueReference="468" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[8].sonar[9].x" valueReference="469" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[8].sonar[9].y" valueReference="470" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[8].sonar[9].z" valueReference="471" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[8].sonar[9].radius" valueReference="472" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[8].sonar[10].x" valueReference="473" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[8].sonar[10].y" valueReference="474" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[8].sonar[10].z" valueReference="475" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[8].sonar[10].radius" valueReference="476" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[8].sonar[11].x" valueReference="477" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[8].sonar[11].y" valueReference="478" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[8].sonar[11].z" valueReference="479" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[8].sonar[11].radius" valueReference="480" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[8].sonar[12].x" valueReference="481" description="Contact centre x (earth frame)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[8].sonar[12].y" valueReference="482" description="Contact centre y" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[8].sonar[12].z" valueReference="483" description="Contact centre z" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[8].sonar[12].radius" valueReference="484" description="Contact radius" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="auv[1].command.surge_accel" valueReference="485" description="Commanded surge acceleration u̇, computed at the last sample and held" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="auv[1].command.sway_accel" valueReference="486" description="Commanded sway acceleration v̇, computed at the last sample and held" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="auv[1].command.heave_accel" valueReference="487" description="Commanded heave acceleration ẇ, computed at the last sample and held" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="auv[1].command.pitch_accel" valueReference="488" description="Commanded pitch acceleration q̇, computed at the last sample and held" causality="output" variability="continuous">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="auv[1].command.yaw_accel" valueReference="489" description="Commanded yaw acceleration ṙ, computed at the last sample and held" causality="output" variability="continuous">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="auv[1].desired.x" valueReference="490" description="Desired position x at the last sample (NaN if undefined)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="auv[1].desired.y" valueReference="491" description="Desired position y at the last sample (NaN if undefined)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="auv[1].desired.z" valueReference="492" description="Desired position z at the last sample (NaN if undefined)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="auv[1].window" valueReference="493" description="Prediction window P of the last solve" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="auv[1].cost" valueReference="494" description="Best cost J of the last solve" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="auv[1].compute_time" valueReference="495" description="Wall time of the last solve" causality="output" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="auv[1].feasible" valueReference="496" description="The last plan satisfies the danger-zone constraint" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="auv[1].solve_failed" valueReference="497" description="The last solve failed (the previous command is held)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="auv[1].metrics.path_length" valueReference="498" description="Path length so far (sampled at k·T)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="auv[1].metrics.tc_mean" valueReference="499" description="Mean duty cycle T_CPU/T of this vehicle&apos;s solves" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="auv[1].metrics.tc_max" valueReference="500" description="Largest duty cycle of this vehicle&apos;s solves" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="auv[2].command.surge_accel" valueReference="501" description="Commanded surge acceleration u̇, computed at the last sample and held" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="auv[2].command.sway_accel" valueReference="502" description="Commanded sway acceleration v̇, computed at the last sample and held" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="auv[2].command.heave_accel" valueReference="503" description="Commanded heave acceleration ẇ, computed at the last sample and held" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="auv[2].command.pitch_accel" valueReference="504" description="Commanded pitch acceleration q̇, computed at the last sample and held" causality="output" variability="continuous">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="auv[2].command.yaw_accel" valueReference="505" description="Commanded yaw acceleration ṙ, computed at the last sample and held" causality="output" variability="continuous">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="auv[2].desired.x" valueReference="506" description="Desired position x at the last sample (NaN if undefined)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="auv[2].desired.y" valueReference="507" description="Desired position y at the last sample (NaN if undefined)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="auv[2].desired.z" valueReference="508" description="Desired position z at the last sample (NaN if undefined)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="auv[2].window" valueReference="509" description="Prediction window P of the last solve" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="auv[2].cost" valueReference="510" description="Best cost J of the last solve" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="auv[2].compute_time" valueReference="511" description="Wall time of the last solve" causality="output" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="auv[2].feasible" valueReference="512" description="The last plan satisfies the danger-zone constraint" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="auv[2].solve_failed" valueReference="513" description="The last solve failed (the previous command is held)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="auv[2].metrics.path_length" valueReference="514" description="Path length so far (sampled at k·T)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="auv[2].metrics.tc_mean" valueReference="515" description="Mean duty cycle T_CPU/T of this vehicle&apos;s solves" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="auv[2].metrics.tc_max" valueReference="516" description="Largest duty cycle of this vehicle&apos;s solves" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="auv[3].command.surge_accel" valueReference="517" description="Commanded surge acceleration u̇, computed at the last sample and held" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="auv[3].command.sway_accel" valueReference="518" description="Commanded sway acceleration v̇, computed at the last sample and held" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="auv[3].command.heave_accel" valueReference="519" description="Commanded heave acceleration ẇ, computed at the last sample and held" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="auv[3].command.pitch_accel" valueReference="520" description="Commanded pitch acceleration q̇, computed at the last sample and held" causality="output" variability="continuous">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="auv[3].command.yaw_accel" valueReference="521" description="Commanded yaw acceleration ṙ, computed at the last sample and held" causality="output" variability="continuous">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="auv[3].desired.x" valueReference="522" description="Desired position x at the last sample (NaN if undefined)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="auv[3].desired.y" valueReference="523" description="Desired position y at the last sample (NaN if undefined)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="auv[3].desired.z" valueReference="524" description="Desired position z at the last sample (NaN if undefined)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="auv[3].window" valueReference="525" description="Prediction window P of the last solve" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="auv[3].cost" valueReference="526" description="Best cost J of the last solve" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="auv[3].compute_time" valueReference="527" description="Wall time of the last solve" causality="output" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="auv[3].feasible" valueReference="528" description="The last plan satisfies the danger-zone constraint" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="auv[3].solve_failed" valueReference="529" description="The last solve failed (the previous command is held)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="auv[3].metrics.path_length" valueReference="530" description="Path length so far (sampled at k·T)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="auv[3].metrics.tc_mean" valueReference="531" description="Mean duty cycle T_CPU/T of this vehicle&apos;s solves" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="auv[3].metrics.tc_max" valueReference="532" description="Largest duty cycle of this vehicle&apos;s solves" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="auv[4].command.surge_accel" valueReference="533" description="Commanded surge acceleration u̇, computed at the last sample and held" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="auv[4].command.sway_accel" valueReference="534" description="Commanded sway acceleration v̇, computed at the last sample and held" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="auv[4].command.heave_accel" valueReference="535" description="Commanded heave acceleration ẇ, computed at the last sample and held" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="auv[4].command.pitch_accel" valueReference="536" description="Commanded pitch acceleration q̇, computed at the last sample and held" causality="output" variability="continuous">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="auv[4].command.yaw_accel" valueReference="537" description="Commanded yaw acceleration ṙ, computed at the last sample and held" causality="output" variability="continuous">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="auv[4].desired.x" valueReference="538" description="Desired position x at the last sample (NaN if undefined)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="auv[4].desired.y" valueReference="539" description="Desired position y at the last sample (NaN if undefined)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="auv[4].desired.z" valueReference="540" description="Desired position z at the last sample (NaN if undefined)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="auv[4].window" valueReference="541" description="Prediction window P of the last solve" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="auv[4].cost" valueReference="542" description="Best cost J of the last solve" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="auv[4].compute_time" valueReference="543" description="Wall time of the last solve" causality="output" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="auv[4].feasible" valueReference="544" description="The last plan satisfies the danger-zone constraint" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="auv[4].solve_failed" valueReference="545" description="The last solve failed (the previous command is held)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="auv[4].metrics.path_length" valueReference="546" description="Path length so far (sampled at k·T)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="auv[4].metrics.tc_mean" valueReference="547" description="Mean duty cycle T_CPU/T of this vehicle&apos;s solves" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="auv[4].metrics.tc_max" valueReference="548" description="Largest duty cycle of this vehicle&apos;s solves" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="auv[5].command.surge_accel" valueReference="549" description="Commanded surge acceleration u̇, computed at the last sample and held" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="auv[5].command.sway_accel" valueReference="550" description="Commanded sway acceleration v̇, computed at the last sample and held" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="auv[5].command.heave_accel" valueReference="551" description="Commanded heave acceleration ẇ, computed at the last sample and held" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="auv[5].command.pitch_accel" valueReference="552" description="Commanded pitch acceleration q̇, computed at the last sample and held" causality="output" variability="continuous">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="auv[5].command.yaw_accel" valueReference="553" description="Commanded yaw acceleration ṙ, computed at the last sample and held" causality="output" variability="continuous">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="auv[5].desired.x" valueReference="554" description="Desired position x at the last sample (NaN if undefined)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="auv[5].desired.y" valueReference="555" description="Desired position y at the last sample (NaN if undefined)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="auv[5].desired.z" valueReference="556" description="Desired position z at the last sample (NaN if undefined)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="auv[5].window" valueReference="557" description="Prediction window P of the last solve" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="auv[5].cost" valueReference="558" description="Best cost J of the last solve" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="auv[5].compute_time" valueReference="559" description="Wall time of the last solve" causality="output" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="auv[5].feasible" valueReference="560" description="The last plan satisfies the danger-zone constraint" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="auv[5].solve_failed" valueReference="561" description="The last solve failed (the previous command is held)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="auv[5].metrics.path_length" valueReference="562" description="Path length so far (sampled at k·T)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="auv[5].metrics.tc_mean" valueReference="563" description="Mean duty cycle T_CPU/T of this vehicle&apos;s solves" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="auv[5].metrics.tc_max" valueReference="564" description="Largest duty cycle of this vehicle&apos;s solves" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="auv[6].command.surge_accel" valueReference="565" description="Commanded surge acceleration u̇, computed at the last sample and held" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="auv[6].command.sway_accel" valueReference="566" description="Commanded sway acceleration v̇, computed at the last sample and held" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="auv[6].command.heave_accel" valueReference="567" description="Commanded heave acceleration ẇ, computed at the last sample and held" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="auv[6].command.pitch_accel" valueReference="568" description="Commanded pitch acceleration q̇, computed at the last sample and held" causality="output" variability="continuous">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="auv[6].command.yaw_accel" valueReference="569" description="Commanded yaw acceleration ṙ, computed at the last sample and held" causality="output" variability="continuous">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="auv[6].desired.x" valueReference="570" description="Desired position x at the last sample (NaN if undefined)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="auv[6].desired.y" valueReference="571" description="Desired position y at the last sample (NaN if undefined)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="auv[6].desired.z" valueReference="572" description="Desired position z at the last sample (NaN if undefined)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="auv[6].window" valueReference="573" description="Prediction window P of the last solve" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="auv[6].cost" valueReference="574" description="Best cost J of the last solve" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="auv[6].compute_time" valueReference="575" description="Wall time of the last solve" causality="output" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="auv[6].feasible" valueReference="576" description="The last plan satisfies the danger-zone constraint" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="auv[6].solve_failed" valueReference="577" description="The last solve failed (the previous command is held)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="auv[6].metrics.path_length" valueReference="578" description="Path length so far (sampled at k·T)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="auv[6].metrics.tc_mean" valueReference="579" description="Mean duty cycle T_CPU/T of this vehicle&apos;s solves" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="auv[6].metrics.tc_max" valueReference="580" description="Largest duty cycle of this vehicle&apos;s solves" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="auv[7].command.surge_accel" valueReference="581" description="Commanded surge acceleration u̇, computed at the last sample and held" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="auv[7].command.sway_accel" valueReference="582" description="Commanded sway acceleration v̇, computed at the last sample and held" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="auv[7].command.heave_accel" valueReference="583" description="Commanded heave acceleration ẇ, computed at the last sample and held" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="auv[7].command.pitch_accel" valueReference="584" description="Commanded pitch acceleration q̇, computed at the last sample and held" causality="output" variability="continuous">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="auv[7].command.yaw_accel" valueReference="585" description="Commanded yaw acceleration ṙ, computed at the last sample and held" causality="output" variability="continuous">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="auv[7].desired.x" valueReference="586" description="Desired position x at the last sample (NaN if undefined)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="auv[7].desired.y" valueReference="587" description="Desired position y at the last sample (NaN if undefined)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="auv[7].desired.z" valueReference="588" description="Desired position z at the last sample (NaN if undefined)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="auv[7].window" valueReference="589" description="Prediction window P of the last solve" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="auv[7].cost" valueReference="590" description="Best cost J of the last solve" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="auv[7].compute_time" valueReference="591" description="Wall time of the last solve" causality="output" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="auv[7].feasible" valueReference="592" description="The last plan satisfies the danger-zone constraint" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="auv[7].solve_failed" valueReference="593" description="The last solve failed (the previous command is held)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="auv[7].metrics.path_length" valueReference="594" description="Path length so far (sampled at k·T)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="auv[7].metrics.tc_mean" valueReference="595" description="Mean duty cycle T_CPU/T of this vehicle&apos;s solves" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="auv[7].metrics.tc_max" valueReference="596" description="Largest duty cycle of this vehicle&apos;s solves" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="auv[8].command.surge_accel" valueReference="597" description="Commanded surge acceleration u̇, computed at the last sample and held" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="auv[8].command.sway_accel" valueReference="598" description="Commanded sway acceleration v̇, computed at the last sample and held" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="auv[8].command.heave_accel" valueReference="599" description="Commanded heave acceleration ẇ, computed at the last sample and held" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="auv[8].command.pitch_accel" valueReference="600" description="Commanded pitch acceleration q̇, computed at the last sample and held" causality="output" variability="continuous">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="auv[8].command.yaw_accel" valueReference="601" description="Commanded yaw acceleration ṙ, computed at the last sample and held" causality="output" variability="continuous">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="auv[8].desired.x" valueReference="602" description="Desired position x at the last sample (NaN if undefined)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="auv[8].desired.y" valueReference="603" description="Desired position y at the last sample (NaN if undefined)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="auv[8].desired.z" valueReference="604" description="Desired position z at the last sample (NaN if undefined)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="auv[8].window" valueReference="605" description="Prediction window P of the last solve" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="auv[8].cost" valueReference="606" description="Best cost J of the last solve" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="auv[8].compute_time" valueReference="607" description="Wall time of the last solve" causality="output" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="auv[8].feasible" valueReference="608" description="The last plan satisfies the danger-zone constraint" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="auv[8].solve_failed" valueReference="609" description="The last solve failed (the previous command is held)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="auv[8].metrics.path_length" valueReference="610" description="Path length so far (sampled at k·T)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="auv[8].metrics.tc_mean" valueReference="611" description="Mean duty cycle T_CPU/T of this vehicle&apos;s solves" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="auv[8].metrics.tc_max" valueReference="612" description="Largest duty cycle of this vehicle&apos;s solves" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="metrics.iae" valueReference="613" description="IAE: mean position error per vehicle and sample" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="metrics.gs" valueReference="614" description="GS: mean |Δθ| + |Δψ| per vehicle and sample" causality="output" variability="continuous">
      <Real unit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="metrics.vc" valueReference="615" description="VC: mean ‖ν_i − ν_leader‖² per vehicle and sample (SI)" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="metrics.tc_mean" valueReference="616" description="Mean duty cycle T_CPU/T over all solves (the solving thread&apos;s CPU time)" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="metrics.tc_max" valueReference="617" description="Largest duty cycle T_CPU/T of any solve" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="metrics.goal_error" valueReference="618" description="Leader&apos;s distance to the goal at the last sample" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="metrics.time_to_goal" valueReference="619" description="First sample time the leader was within the goal tolerance (the run length if never)" causality="output" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="metrics.goal_reached" valueReference="620" description="The leader reached the goal" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="metrics.mean_window" valueReference="621" description="Mean prediction window over all solves" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="metrics.steps" valueReference="622" description="Samples recorded (periods, including the final one after fmi2Terminate)" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="metrics.duration" valueReference="623" description="Time of the last recorded sample" causality="output" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="metrics.infeasible_solves" valueReference="624" description="Solves whose plan violated the (inflated) danger constraint" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="metrics.failed_solves" valueReference="625" description="Solves that failed (command held)" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="fmu_state.history" valueReference="626" description="Keep the samples for fmi2GetFMUstate (restoring replays them); false: flat memory over any run length, and the FMU state cannot be saved once the controller has sampled" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="auv[1].faults" valueReference="627" description="Fault bits at the last sample: 1 broadcast lost, 2 leader lost (holding station), 4 actuator (motion does not follow the command), 8 solve failed, 16 input rejected, 32 avoiding a stale neighbour; 0 = none" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="auv[2].faults" valueReference="628" description="Fault bits at the last sample: 1 broadcast lost, 2 leader lost (holding station), 4 actuator (motion does not follow the command), 8 solve failed, 16 input rejected, 32 avoiding a stale neighbour; 0 = none" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="auv[3].faults" valueReference="629" description="Fault bits at the last sample: 1 broadcast lost, 2 leader lost (holding station), 4 actuator (motion does not follow the command), 8 solve failed, 16 input rejected, 32 avoiding a stale neighbour; 0 = none" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="auv[4].faults" valueReference="630" description="Fault bits at the last sample: 1 broadcast lost, 2 leader lost (holding station), 4 actuator (motion does not follow the command), 8 solve failed, 16 input rejected, 32 avoiding a stale neighbour; 0 = none" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="auv[5].faults" valueReference="631" description="Fault bits at the last sample: 1 broadcast lost, 2 leader lost (holding station), 4 actuator (motion does not follow the command), 8 solve failed, 16 input rejected, 32 avoiding a stale neighbour; 0 = none" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="auv[6].faults" valueReference="632" description="Fault bits at the last sample: 1 broadcast lost, 2 leader lost (holding station), 4 actuator (motion does not follow the command), 8 solve failed, 16 input rejected, 32 avoiding a stale neighbour; 0 = none" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="auv[7].faults" valueReference="633" description="Fault bits at the last sample: 1 broadcast lost, 2 leader lost (holding station), 4 actuator (motion does not follow the command), 8 solve failed, 16 input rejected, 32 avoiding a stale neighbour; 0 = none" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="auv[8].faults" valueReference="634" description="Fault bits at the last sample: 1 broadcast lost, 2 leader lost (holding station), 4 actuator (motion does not follow the command), 8 solve failed, 16 input rejected, 32 avoiding a stale neighbour; 0 = none" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="delay_compensation" valueReference="635" description="The master passes this FMU&apos;s outputs to the plant one communication step late (Jacobi stepping: libcosim, ecos, SSP readers): sample the plant one step before each control instant k·T and plan from the state predicted at k·T, so the command reaches the plant on time (the metrics are still recorded at k·T). false: sample at k·T (Gauss–Seidel, controller stepped first)" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="metrics.tc_wall_mean" valueReference="636" description="Mean duty cycle by wall time over all solves (includes the time other work held the core)" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="metrics.tc_wall_max" valueReference="637" description="Largest duty cycle by wall time of any solve" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="9" dependencies=""/>
      <Unknown index="10" dependencies=""/>
      <Unknown index="11" dependencies=""/>
      <Unknown index="12" dependencies=""/>
      <Unknown index="486" dependencies=""/>
      <Unknown index="487" dependencies=""/>
      <Unknown index="488" dependencies=""/>
      <Unknown index="489" dependencies=""/>
      <Unknown index="490" dependencies=""/>
      <Unknown index="491" dependencies=""/>
      <Unknown index="492" dependencies=""/>
      <Unknown index="493" dependencies=""/>
      <Unknown index="494" dependencies=""/>
      <Unknown index="495" dependencies=""/>
      <Unknown index="496" dependencies=""/>
      <Unknown index="497" dependencies=""/>
      <Unknown index="498" dependencies=""/>
      <Unknown index="499" dependencies=""/>
      <Unknown index="500" dependencies=""/>
      <Unknown index="501" dependencies=""/>
      <Unknown index="502" dependencies=""/>
      <Unknown index="503" dependencies=""/>
      <Unknown index="504" dependencies=""/>
      <Unknown index="505" dependencies=""/>
      <Unknown index="506" dependencies=""/>
      <Unknown index="507" dependencies=""/>
      <Unknown index="508" dependencies=""/>
      <Unknown index="509" dependencies=""/>
      <Unknown index="510" dependencies=""/>
      <Unknown index="511" dependencies=""/>
      <Unknown index="512" dependencies=""/>
      <Unknown index="513" dependencies=""/>
      <Unknown index="514" dependencies=""/>
      <Unknown index="515" dependencies=""/>
      <Unknown index="516" dependencies=""/>
      <Unknown index="517" dependencies=""/>
      <Unknown index="518" dependencies=""/>
      <Unknown index="519" dependencies=""/>
      <Unknown index="520" dependencies=""/>
      <Unknown index="521" dependencies=""/>
      <Unknown index="522" dependencies=""/>
      <Unknown index="523" dependencies=""/>
      <Unknown index="524" dependencies=""/>
      <Unknown index="525" dependencies=""/>
      <Unknown index="526" dependencies=""/>
      <Unknown index="527" dependencies=""/>
      <Unknown index="528" dependencies=""/>
      <Unknown index="529" dependencies=""/>
      <Unknown index="530" dependencies=""/>
      <Unknown index="531" dependencies=""/>
      <Unknown index="532" dependencies=""/>
      <Unknown index="533" dependencies=""/>
      <Unknown index="534" dependencies=""/>
      <Unknown index="535" dependencies=""/>
      <Unknown index="536" dependencies=""/>
      <Unknown index="537" dependencies=""/>
      <Unknown index="538" dependencies=""/>
      <Unknown index="539" dependencies=""/>
      <Unknown index="540" dependencies=""/>
      <Unknown index="541" dependencies=""/>
      <Unknown index="542" dependencies=""/>
      <Unknown index="543" dependencies=""/>
      <Unknown index="544" dependencies=""/>
      <Unknown index="545" dependencies=""/>
      <Unknown index="546" dependencies=""/>
      <Unknown index="547" dependencies=""/>
      <Unknown index="548" dependencies=""/>
      <Unknown index="549" dependencies=""/>
      <Unknown index="550" dependencies=""/>
      <Unknown index="551" dependencies=""/>
      <Unknown index="552" dependencies=""/>
      <Unknown index="553" dependencies=""/>
      <Unknown index="554" dependencies=""/>
      <Unknown index="555" dependencies=""/>
      <Unknown index="556" dependencies=""/>
      <Unknown index="557" dependencies=""/>
      <Unknown index="558" dependencies=""/>
      <Unknown index="559" dependencies=""/>
      <Unknown index="560" dependencies=""/>
      <Unknown index="561" dependencies=""/>
      <Unknown index="562" dependencies=""/>
      <Unknown index="563" dependencies=""/>
      <Unknown index="564" dependencies=""/>
      <Unknown index="565" dependencies=""/>
      <Unknown index="566" dependencies=""/>
      <Unknown index="567" dependencies=""/>
      <Unknown index="568" dependencies=""/>
      <Unknown index="569" dependencies=""/>
      <Unknown index="570" dependencies=""/>
      <Unknown index="571" dependencies=""/>
      <Unknown index="572" dependencies=""/>
      <Unknown index="573" dependencies=""/>
      <Unknown index="574" dependencies=""/>
      <Unknown index="575" dependencies=""/>
      <Unknown index="576" dependencies=""/>
      <Unknown index="577" dependencies=""/>
      <Unknown index="578" dependencies=""/>
      <Unknown index="579" dependencies=""/>
      <Unknown index="580" dependencies=""/>
      <Unknown index="581" dependencies=""/>
      <Unknown index="582" dependencies=""/>
      <Unknown index="583" dependencies=""/>
      <Unknown index="584" dependencies=""/>
      <Unknown index="585" dependencies=""/>
      <Unknown index="586" dependencies=""/>
      <Unknown index="587" dependencies=""/>
      <Unknown index="588" dependencies=""/>
      <Unknown index="589" dependencies=""/>
      <Unknown index="590" dependencies=""/>
      <Unknown index="591" dependencies=""/>
      <Unknown index="592" dependencies=""/>
      <Unknown index="593" dependencies=""/>
      <Unknown index="594" dependencies=""/>
      <Unknown index="595" dependencies=""/>
      <Unknown index="596" dependencies=""/>
      <Unknown index="597" dependencies=""/>
      <Unknown index="598" dependencies=""/>
      <Unknown index="599" dependencies=""/>
      <Unknown index="600" dependencies=""/>
      <Unknown index="601" dependencies=""/>
      <Unknown index="602" dependencies=""/>
      <Unknown index="603" dependencies=""/>
      <Unknown index="604" dependencies=""/>
      <Unknown index="605" dependencies=""/>
      <Unknown index="606" dependencies=""/>
      <Unknown index="607" dependencies=""/>
      <Unknown index="608" dependencies=""/>
      <Unknown index="609" dependencies=""/>
      <Unknown index="610" dependencies=""/>
      <Unknown index="611" dependencies=""/>
      <Unknown index="612" dependencies=""/>
      <Unknown index="613" dependencies=""/>
      <Unknown index="614" dependencies=""/>
      <Unknown index="615" dependencies=""/>
      <Unknown index="616" dependencies=""/>
      <Unknown index="617" dependencies=""/>
      <Unknown index="618" dependencies=""/>
      <Unknown index="619" dependencies=""/>
      <Unknown index="620" dependencies=""/>
      <Unknown index="621" dependencies=""/>
      <Unknown index="622" dependencies=""/>
      <Unknown index="623" dependencies=""/>
      <Unknown index="624" dependencies=""/>
      <Unknown index="625" dependencies=""/>
      <Unknown index="626" dependencies=""/>
      <Unknown index="628" dependencies=""/>
      <Unknown index="629" dependencies=""/>
      <Unknown index="630" dependencies=""/>
      <Unknown index="631" dependencies=""/>
      <Unknown index="632" dependencies=""/>
      <Unknown index="633" dependencies=""/>
      <Unknown index="634" dependencies=""/>
      <Unknown index="635" dependencies=""/>
      <Unknown index="637" dependencies=""/>
      <Unknown index="638" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="9"/>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="486"/>
      <Unknown index="487"/>
      <Unknown index="488"/>
      <Unknown index="489"/>
      <Unknown index="490"/>
      <Unknown index="491"/>
      <Unknown index="492"/>
      <Unknown index="493"/>
      <Unknown index="494"/>
      <Unknown index="495"/>
      <Unknown index="496"/>
      <Unknown index="497"/>
      <Unknown index="498"/>
      <Unknown index="499"/>
      <Unknown index="500"/>
      <Unknown index="501"/>
      <Unknown index="502"/>
      <Unknown index="503"/>
      <Unknown index="504"/>
      <Unknown index="505"/>
      <Unknown index="506"/>
      <Unknown index="507"/>
      <Unknown index="508"/>
      <Unknown index="509"/>
      <Unknown index="510"/>
      <Unknown index="511"/>
      <Unknown index="512"/>
      <Unknown index="513"/>
      <Unknown index="514"/>
      <Unknown index="515"/>
      <Unknown index="516"/>
      <Unknown index="517"/>
      <Unknown index="518"/>
      <Unknown index="519"/>
      <Unknown index="520"/>
      <Unknown index="521"/>
      <Unknown index="522"/>
      <Unknown index="523"/>
      <Unknown index="524"/>
      <Unknown index="525"/>
      <Unknown index="526"/>
      <Unknown index="527"/>
      <Unknown index="528"/>
      <Unknown index="529"/>
      <Unknown index="530"/>
      <Unknown index="531"/>
      <Unknown index="532"/>
      <Unknown index="533"/>
      <Unknown index="534"/>
      <Unknown index="535"/>
      <Unknown index="536"/>
      <Unknown index="537"/>
      <Unknown index="538"/>
      <Unknown index="539"/>
      <Unknown index="540"/>
      <Unknown index="541"/>
      <Unknown index="542"/>
      <Unknown index="543"/>
      <Unknown index="544"/>
      <Unknown index="545"/>
      <Unknown index="546"/>
      <Unknown index="547"/>
      <Unknown index="548"/>
      <Unknown index="549"/>
      <Unknown index="550"/>
      <Unknown index="551"/>
      <Unknown index="552"/>
      <Unknown index="553"/>
      <Unknown index="554"/>
      <Unknown index="555"/>
      <Unknown index="556"/>
      <Unknown index="557"/>
      <Unknown index="558"/>
      <Unknown index="559"/>
      <Unknown index="560"/>
      <Unknown index="561"/>
      <Unknown index="562"/>
      <Unknown index="563"/>
      <Unknown index="564"/>
      <Unknown index="565"/>
      <Unknown index="566"/>
      <Unknown index="567"/>
      <Unknown index="568"/>
      <Unknown index="569"/>
      <Unknown index="570"/>
      <Unknown index="571"/>
      <Unknown index="572"/>
      <Unknown index="573"/>
      <Unknown index="574"/>
      <Unknown index="575"/>
      <Unknown index="576"/>
      <Unknown index="577"/>
      <Unknown index="578"/>
      <Unknown index="579"/>
      <Unknown index="580"/>
      <Unknown index="581"/>
      <Unknown index="582"/>
      <Unknown index="583"/>
      <Unknown index="584"/>
      <Unknown index="585"/>
      <Unknown index="586"/>
      <Unknown index="587"/>
      <Unknown index="588"/>
      <Unknown index="589"/>
      <Unknown index="590"/>
      <Unknown index="591"/>
      <Unknown index="592"/>
      <Unknown index="593"/>
      <Unknown index="594"/>
      <Unknown index="595"/>
      <Unknown index="596"/>
      <Unknown index="597"/>
      <Unknown index="598"/>
      <Unknown index="599"/>
      <Unknown index="600"/>
      <Unknown index="601"/>
      <Unknown index="602"/>
      <Unknown index="603"/>
      <Unknown index="604"/>
      <Unknown index="605"/>
      <Unknown index="606"/>
      <Unknown index="607"/>
      <Unknown index="608"/>
      <Unknown index="609"/>
      <Unknown index="610"/>
      <Unknown index="611"/>
      <Unknown index="612"/>
      <Unknown index="613"/>
      <Unknown index="614"/>
      <Unknown index="615"/>
      <Unknown index="616"/>
      <Unknown index="617"/>
      <Unknown index="618"/>
      <Unknown index="619"/>
      <Unknown index="620"/>
      <Unknown index="621"/>
      <Unknown index="622"/>
      <Unknown index="623"/>
      <Unknown index="624"/>
      <Unknown index="625"/>
      <Unknown index="626"/>
      <Unknown index="628"/>
      <Unknown index="629"/>
      <Unknown index="630"/>
      <Unknown index="631"/>
      <Unknown index="632"/>
      <Unknown index="633"/>
      <Unknown index="634"/>
      <Unknown index="635"/>
      <Unknown index="637"/>
      <Unknown index="638"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
