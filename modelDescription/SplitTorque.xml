<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="SplitTorque" guid="{edaa0f61-7e7a-4b50-dcd9-c28498eb248d}" description="Split-torque helicopter transmission with balance beam ([Rashidi &amp; Krantz 1992]): speed-driven pinion, torque-driven bull gear" generationTool="geartrain 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="SplitTorque" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="um" factor="1e6"/>
      <DisplayUnit name="mm" factor="1e3"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="rpm" factor="9.549296585513721"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="kN" factor="1e-3"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="N.m/rad">
      <BaseUnit kg="1" m="2" s="-2" rad="-1"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
      <DisplayUnit name="kW" factor="1e-3"/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
      <DisplayUnit name="kJ" factor="1e-3"/>
    </Unit>
    <Unit name="Pa.s">
      <BaseUnit kg="1" m="-1" s="-1"/>
      <DisplayUnit name="mPa.s" factor="1e3"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="lifecycle and step events"/>
    <Category name="logAdvice" description="advice about the physics and the numbers (what real gears would not do, an unusual value, a tolerance taken within its range): logged as warnings, the call returns fmi2OK"/>
    <Category name="logStatusDiscard" description="steps refused before they ran (fmi2Discard), with the reason"/>
    <Category name="logStatusError" description="calls that returned fmi2Error, with the reason"/>
    <Category name="logStatusFatal" description="calls that returned fmi2Fatal"/>
    <Category name="logAll" description="everything"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="0.05" tolerance="1e-4" stepSize="1e-4"/>
  <ModelVariables>
    <ScalarVariable name="input.speed" valueReference="0" description="prescribed speed at port input" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5" start="919.2300104403735"/>
    </ScalarVariable>
    <ScalarVariable name="input.torque" valueReference="1" description="torque the port shaft applies to the train at input, positive in the forward sense of its member, the way it turns when the reference speed is positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" min="-1e10" max="1e10"/>
    </ScalarVariable>
    <ScalarVariable name="input.angle" valueReference="2" description="angle of port node input" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="input.power" valueReference="3" description="mean power the port input put into the train over the last communication step (negative: taken out)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="output.torque" valueReference="4" description="torque applied at port output, positive in the forward sense of its member, the way it turns when the reference speed is positive (a load is negative)" causality="input" variability="continuous">
      <Real unit="N.m" min="-1e10" max="1e10" start="-8177.1"/>
    </ScalarVariable>
    <ScalarVariable name="output.speed" valueReference="5" description="speed of port node output" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="output.angle" valueReference="6" description="angle of port node output" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="output.power" valueReference="7" description="mean power the port output put into the train over the last communication step (negative: taken out)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_1.dte" valueReference="8" description="dynamic transmission error along the tooth normal, v^T q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_1.force" valueReference="9" description="dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_1.stiffness" valueReference="10" description="mesh stiffness k(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" min="-1e14" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_1.ste" valueReference="11" description="static transmission error e(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_1.dte_rms" valueReference="12" description="RMS of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_1.dte_pp" valueReference="13" description="peak-to-peak of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_1.contact" valueReference="14" description="flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash, or pressed by less than 10 nm), -1 the back flanks" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_1.force_max" valueReference="15" description="largest tooth force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_1.power_loss" valueReference="16" description="mean power lost in the mesh over the last communication step: the teeth&apos;s sliding friction and the mesh damping" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_1.friction_force" valueReference="17" description="sliding friction force of the teeth now, across the line of action in the transverse plane: the force the first gear exerts on the second along e_z x l, l the line of action (it changes sign where a pair passes the pitch point; 0 without friction)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_1.friction_coefficient_used" valueReference="18" description="friction coefficient of the teeth in this communication step (ISO/TR 14179-2&apos;s follows the last step&apos;s load and the speed)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_2.dte" valueReference="19" description="dynamic transmission error along the tooth normal, v^T q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_2.force" valueReference="20" description="dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_2.stiffness" valueReference="21" description="mesh stiffness k(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" min="-1e14" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_2.ste" valueReference="22" description="static transmission error e(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_2.dte_rms" valueReference="23" description="RMS of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_2.dte_pp" valueReference="24" description="peak-to-peak of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_2.contact" valueReference="25" description="flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash, or pressed by less than 10 nm), -1 the back flanks" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_2.force_max" valueReference="26" description="largest tooth force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_2.power_loss" valueReference="27" description="mean power lost in the mesh over the last communication step: the teeth&apos;s sliding friction and the mesh damping" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_2.friction_force" valueReference="28" description="sliding friction force of the teeth now, across the line of action in the transverse plane: the force the first gear exerts on the second along e_z x l, l the line of action (it changes sign where a pair passes the pitch point; 0 without friction)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_2.friction_coefficient_used" valueReference="29" description="friction coefficient of the teeth in this communication step (ISO/TR 14179-2&apos;s follows the last step&apos;s load and the speed)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_bull.dte" valueReference="30" description="dynamic transmission error along the tooth normal, v^T q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_bull.force" valueReference="31" description="dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_bull.stiffness" valueReference="32" description="mesh stiffness k(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" min="-1e14" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_bull.ste" valueReference="33" description="static transmission error e(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_bull.dte_rms" valueReference="34" description="RMS of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_bull.dte_pp" valueReference="35" description="peak-to-peak of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_bull.contact" valueReference="36" description="flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash, or pressed by less than 10 nm), -1 the back flanks" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_bull.force_max" valueReference="37" description="largest tooth force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_bull.power_loss" valueReference="38" description="mean power lost in the mesh over the last communication step: the teeth&apos;s sliding friction and the mesh damping" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_bull.friction_force" valueReference="39" description="sliding friction force of the teeth now, across the line of action in the transverse plane: the force the first gear exerts on the second along e_z x l, l the line of action (it changes sign where a pair passes the pitch point; 0 without friction)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_bull.friction_coefficient_used" valueReference="40" description="friction coefficient of the teeth in this communication step (ISO/TR 14179-2&apos;s follows the last step&apos;s load and the speed)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_bull.dte" valueReference="41" description="dynamic transmission error along the tooth normal, v^T q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_bull.force" valueReference="42" description="dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_bull.stiffness" valueReference="43" description="mesh stiffness k(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" min="-1e14" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_bull.ste" valueReference="44" description="static transmission error e(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_bull.dte_rms" valueReference="45" description="RMS of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_bull.dte_pp" valueReference="46" description="peak-to-peak of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_bull.contact" valueReference="47" description="flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash, or pressed by less than 10 nm), -1 the back flanks" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_bull.force_max" valueReference="48" description="largest tooth force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_bull.power_loss" valueReference="49" description="mean power lost in the mesh over the last communication step: the teeth&apos;s sliding friction and the mesh damping" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_bull.friction_force" valueReference="50" description="sliding friction force of the teeth now, across the line of action in the transverse plane: the force the first gear exerts on the second along e_z x l, l the line of action (it changes sign where a pair passes the pitch point; 0 without friction)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_bull.friction_coefficient_used" valueReference="51" description="friction coefficient of the teeth in this communication step (ISO/TR 14179-2&apos;s follows the last step&apos;s load and the speed)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_bearing.fx" valueReference="52" description="force bearing pinion_bearing transmits to the housing along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_bearing.fy" valueReference="53" description="force bearing pinion_bearing transmits to the housing along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_bearing.fz" valueReference="54" description="force bearing pinion_bearing transmits to the housing along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_bearing.power_loss" valueReference="55" description="mean power lost in bearing pinion_bearing over the last communication step: its drag and load-dependent friction (its damping counts in train.power_loss)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_bearing.fx" valueReference="56" description="force bearing compound_1_bearing transmits to the housing along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_bearing.fy" valueReference="57" description="force bearing compound_1_bearing transmits to the housing along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_bearing.fz" valueReference="58" description="force bearing compound_1_bearing transmits to the housing along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_bearing.power_loss" valueReference="59" description="mean power lost in bearing compound_1_bearing over the last communication step: its drag and load-dependent friction (its damping counts in train.power_loss)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_bearing.fx" valueReference="60" description="force bearing compound_2_bearing transmits to the housing along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_bearing.fy" valueReference="61" description="force bearing compound_2_bearing transmits to the housing along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_bearing.fz" valueReference="62" description="force bearing compound_2_bearing transmits to the housing along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_bearing.power_loss" valueReference="63" description="mean power lost in bearing compound_2_bearing over the last communication step: its drag and load-dependent friction (its damping counts in train.power_loss)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="bull_bearing.fx" valueReference="64" description="force bearing bull_bearing transmits to the housing along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="bull_bearing.fy" valueReference="65" description="force bearing bull_bearing transmits to the housing along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="bull_bearing.fz" valueReference="66" description="force bearing bull_bearing transmits to the housing along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="bull_bearing.power_loss" valueReference="67" description="mean power lost in bearing bull_bearing over the last communication step: its drag and load-dependent friction (its damping counts in train.power_loss)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="pinion.x" valueReference="68" description="translation of the body of gear pinion along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="pinion.y" valueReference="69" description="translation of the body of gear pinion along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="pinion.z" valueReference="70" description="translation of the body of gear pinion along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="pinion.speed" valueReference="71" description="speed of gear pinion" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_helix.x" valueReference="72" description="translation of the body of gear compound_1_helix along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_helix.y" valueReference="73" description="translation of the body of gear compound_1_helix along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_helix.z" valueReference="74" description="translation of the body of gear compound_1_helix along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_helix.speed" valueReference="75" description="speed of gear compound_1_helix" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_spur.x" valueReference="76" description="translation of the body of gear compound_1_spur along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_spur.y" valueReference="77" description="translation of the body of gear compound_1_spur along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_spur.z" valueReference="78" description="translation of the body of gear compound_1_spur along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_spur.speed" valueReference="79" description="speed of gear compound_1_spur" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_helix.x" valueReference="80" description="translation of the body of gear compound_2_helix along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_helix.y" valueReference="81" description="translation of the body of gear compound_2_helix along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_helix.z" valueReference="82" description="translation of the body of gear compound_2_helix along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_helix.speed" valueReference="83" description="speed of gear compound_2_helix" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_spur.x" valueReference="84" description="translation of the body of gear compound_2_spur along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_spur.y" valueReference="85" description="translation of the body of gear compound_2_spur along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_spur.z" valueReference="86" description="translation of the body of gear compound_2_spur along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_spur.speed" valueReference="87" description="speed of gear compound_2_spur" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="bull.x" valueReference="88" description="translation of the body of gear bull along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="bull.y" valueReference="89" description="translation of the body of gear bull along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="bull.z" valueReference="90" description="translation of the body of gear bull along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="bull.speed" valueReference="91" description="speed of gear bull" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="beam.angle" valueReference="92" description="tilt of the balance beam" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="beam.z" valueReference="93" description="axial translation of the balance beam" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="split.load_sharing" valueReference="94" description="load sharing coefficient Omega: the largest N max(P_k) / sum max(P_k) over the tooth periods so far ([Double-input split n.d.] eq. 10-12)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="split.load_sharing_period" valueReference="95" description="N max(P_k) / sum max(P_k) over the last complete tooth period ([Double-input split n.d.] eq. 10)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="confluence.load_sharing" valueReference="96" description="load sharing coefficient Omega: the largest N max(P_k) / sum max(P_k) over the tooth periods so far ([Double-input split n.d.] eq. 10-12)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="confluence.load_sharing_period" valueReference="97" description="N max(P_k) / sum max(P_k) over the last complete tooth period ([Double-input split n.d.] eq. 10)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="train.power_loss" valueReference="98" description="mean power the whole train lost over the last communication step: teeth friction, bearing losses and every damper" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="train.efficiency" valueReference="99" description="1 - loss / (power the ports put in), means over the last communication step, whichever way the power flows: never above 1; the ports&apos; power out over in over whole mesh cycles of steady running; 0 while no power flows in or the stored energy pays the losses" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="train.heat" valueReference="100" description="heat the train&apos;s losses made since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" displayUnit="kJ" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="mode[1].frequency" valueReference="101" description="natural frequency 1 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[1].torsional" valueReference="102" description="fraction of the kinetic energy of mode 1 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[1].lateral" valueReference="103" description="fraction of the kinetic energy of mode 1 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[1].axial" valueReference="104" description="fraction of the kinetic energy of mode 1 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[1].tilt" valueReference="105" description="fraction of the kinetic energy of mode 1 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[1].mesh_strain" valueReference="106" description="fraction of the strain energy of mode 1 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[1].bearing_strain" valueReference="107" description="fraction of the strain energy of mode 1 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[1].part" valueReference="108" description="part with the largest share of the kinetic energy of mode 1: 1 = pinion, 2 = compound_1_helix, 3 = compound_1_spur, 4 = compound_2_helix, 5 = compound_2_spur, 6 = bull, 7 = input, 8 = output, 9 = beam" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[2].frequency" valueReference="109" description="natural frequency 2 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[2].torsional" valueReference="110" description="fraction of the kinetic energy of mode 2 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[2].lateral" valueReference="111" description="fraction of the kinetic energy of mode 2 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[2].axial" valueReference="112" description="fraction of the kinetic energy of mode 2 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[2].tilt" valueReference="113" description="fraction of the kinetic energy of mode 2 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[2].mesh_strain" valueReference="114" description="fraction of the strain energy of mode 2 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[2].bearing_strain" valueReference="115" description="fraction of the strain energy of mode 2 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[2].part" valueReference="116" description="part with the largest share of the kinetic energy of mode 2: 1 = pinion, 2 = compound_1_helix, 3 = compound_1_spur, 4 = compound_2_helix, 5 = compound_2_spur, 6 = bull, 7 = input, 8 = output, 9 = beam" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[3].frequency" valueReference="117" description="natural frequency 3 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[3].torsional" valueReference="118" description="fraction of the kinetic energy of mode 3 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[3].lateral" valueReference="119" description="fraction of the kinetic energy of mode 3 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[3].axial" valueReference="120" description="fraction of the kinetic energy of mode 3 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[3].tilt" valueReference="121" description="fraction of the kinetic energy of mode 3 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[3].mesh_strain" valueReference="122" description="fraction of the strain energy of mode 3 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[3].bearing_strain" valueReference="123" description="fraction of the strain energy of mode 3 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[3].part" valueReference="124" description="part with the largest share of the kinetic energy of mode 3: 1 = pinion, 2 = compound_1_helix, 3 = compound_1_spur, 4 = compound_2_helix, 5 = compound_2_spur, 6 = bull, 7 = input, 8 = output, 9 = beam" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[4].frequency" valueReference="125" description="natural frequency 4 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[4].torsional" valueReference="126" description="fraction of the kinetic energy of mode 4 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[4].lateral" valueReference="127" description="fraction of the kinetic energy of mode 4 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[4].axial" valueReference="128" description="fraction of the kinetic energy of mode 4 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[4].tilt" valueReference="129" description="fraction of the kinetic energy of mode 4 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[4].mesh_strain" valueReference="130" description="fraction of the strain energy of mode 4 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[4].bearing_strain" valueReference="131" description="fraction of the strain energy of mode 4 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[4].part" valueReference="132" description="part with the largest share of the kinetic energy of mode 4: 1 = pinion, 2 = compound_1_helix, 3 = compound_1_spur, 4 = compound_2_helix, 5 = compound_2_spur, 6 = bull, 7 = input, 8 = output, 9 = beam" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[5].frequency" valueReference="133" description="natural frequency 5 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[5].torsional" valueReference="134" description="fraction of the kinetic energy of mode 5 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[5].lateral" valueReference="135" description="fraction of the kinetic energy of mode 5 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[5].axial" valueReference="136" description="fraction of the kinetic energy of mode 5 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[5].tilt" valueReference="137" description="fraction of the kinetic energy of mode 5 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[5].mesh_strain" valueReference="138" description="fraction of the strain energy of mode 5 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[5].bearing_strain" valueReference="139" description="fraction of the strain energy of mode 5 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[5].part" valueReference="140" description="part with the largest share of the kinetic energy of mode 5: 1 = pinion, 2 = compound_1_helix, 3 = compound_1_spur, 4 = compound_2_helix, 5 = compound_2_spur, 6 = bull, 7 = input, 8 = output, 9 = beam" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[6].frequency" valueReference="141" description="natural frequency 6 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[6].torsional" valueReference="142" description="fraction of the kinetic energy of mode 6 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[6].lateral" valueReference="143" description="fraction of the kinetic energy of mode 6 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[6].axial" valueReference="144" description="fraction of the kinetic energy of mode 6 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[6].tilt" valueReference="145" description="fraction of the kinetic energy of mode 6 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[6].mesh_strain" valueReference="146" description="fraction of the strain energy of mode 6 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[6].bearing_strain" valueReference="147" description="fraction of the strain energy of mode 6 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[6].part" valueReference="148" description="part with the largest share of the kinetic energy of mode 6: 1 = pinion, 2 = compound_1_helix, 3 = compound_1_spur, 4 = compound_2_helix, 5 = compound_2_spur, 6 = bull, 7 = input, 8 = output, 9 = beam" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[7].frequency" valueReference="149" description="natural frequency 7 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[7].torsional" valueReference="150" description="fraction of the kinetic energy of mode 7 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[7].lateral" valueReference="151" description="fraction of the kinetic energy of mode 7 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[7].axial" valueReference="152" description="fraction of the kinetic energy of mode 7 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[7].tilt" valueReference="153" description="fraction of the kinetic energy of mode 7 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[7].mesh_strain" valueReference="154" description="fraction of the strain energy of mode 7 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[7].bearing_strain" valueReference="155" description="fraction of the strain energy of mode 7 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[7].part" valueReference="156" description="part with the largest share of the kinetic energy of mode 7: 1 = pinion, 2 = compound_1_helix, 3 = compound_1_spur, 4 = compound_2_helix, 5 = compound_2_spur, 6 = bull, 7 = input, 8 = output, 9 = beam" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[8].frequency" valueReference="157" description="natural frequency 8 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[8].torsional" valueReference="158" description="fraction of the kinetic energy of mode 8 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[8].lateral" valueReference="159" description="fraction of the kinetic energy of mode 8 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[8].axial" valueReference="160" description="fraction of the kinetic energy of mode 8 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[8].tilt" valueReference="161" description="fraction of the kinetic energy of mode 8 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[8].mesh_strain" valueReference="162" description="fraction of the strain energy of mode 8 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[8].bearing_strain" valueReference="163" description="fraction of the strain energy of mode 8 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[8].part" valueReference="164" description="part with the largest share of the kinetic energy of mode 8: 1 = pinion, 2 = compound_1_helix, 3 = compound_1_spur, 4 = compound_2_helix, 5 = compound_2_spur, 6 = bull, 7 = input, 8 = output, 9 = beam" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[9].frequency" valueReference="165" description="natural frequency 9 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[9].torsional" valueReference="166" description="fraction of the kinetic energy of mode 9 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[9].lateral" valueReference="167" description="fraction of the kinetic energy of mode 9 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[9].axial" valueReference="168" description="fraction of the kinetic energy of mode 9 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[9].tilt" valueReference="169" description="fraction of the kinetic energy of mode 9 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[9].mesh_strain" valueReference="170" description="fraction of the strain energy of mode 9 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[9].bearing_strain" valueReference="171" description="fraction of the strain energy of mode 9 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[9].part" valueReference="172" description="part with the largest share of the kinetic energy of mode 9: 1 = pinion, 2 = compound_1_helix, 3 = compound_1_spur, 4 = compound_2_helix, 5 = compound_2_spur, 6 = bull, 7 = input, 8 = output, 9 = beam" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[10].frequency" valueReference="173" description="natural frequency 10 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[10].torsional" valueReference="174" description="fraction of the kinetic energy of mode 10 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[10].lateral" valueReference="175" description="fraction of the kinetic energy of mode 10 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[10].axial" valueReference="176" description="fraction of the kinetic energy of mode 10 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[10].tilt" valueReference="177" description="fraction of the kinetic energy of mode 10 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[10].mesh_strain" valueReference="178" description="fraction of the strain energy of mode 10 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[10].bearing_strain" valueReference="179" description="fraction of the strain energy of mode 10 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[10].part" valueReference="180" description="part with the largest share of the kinetic energy of mode 10: 1 = pinion, 2 = compound_1_helix, 3 = compound_1_spur, 4 = compound_2_helix, 5 = compound_2_spur, 6 = bull, 7 = input, 8 = output, 9 = beam" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[11].frequency" valueReference="181" description="natural frequency 11 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[11].torsional" valueReference="182" description="fraction of the kinetic energy of mode 11 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[11].lateral" valueReference="183" description="fraction of the kinetic energy of mode 11 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[11].axial" valueReference="184" description="fraction of the kinetic energy of mode 11 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[11].tilt" valueReference="185" description="fraction of the kinetic energy of mode 11 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[11].mesh_strain" valueReference="186" description="fraction of the strain energy of mode 11 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[11].bearing_strain" valueReference="187" description="fraction of the strain energy of mode 11 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[11].part" valueReference="188" description="part with the largest share of the kinetic energy of mode 11: 1 = pinion, 2 = compound_1_helix, 3 = compound_1_spur, 4 = compound_2_helix, 5 = compound_2_spur, 6 = bull, 7 = input, 8 = output, 9 = beam" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[12].frequency" valueReference="189" description="natural frequency 12 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[12].torsional" valueReference="190" description="fraction of the kinetic energy of mode 12 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[12].lateral" valueReference="191" description="fraction of the kinetic energy of mode 12 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[12].axial" valueReference="192" description="fraction of the kinetic energy of mode 12 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[12].tilt" valueReference="193" description="fraction of the kinetic energy of mode 12 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[12].mesh_strain" valueReference="194" description="fraction of the strain energy of mode 12 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[12].bearing_strain" valueReference="195" description="fraction of the strain energy of mode 12 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[12].part" valueReference="196" description="part with the largest share of the kinetic energy of mode 12: 1 = pinion, 2 = compound_1_helix, 3 = compound_1_spur, 4 = compound_2_helix, 5 = compound_2_spur, 6 = bull, 7 = input, 8 = output, 9 = beam" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[13].frequency" valueReference="197" description="natural frequency 13 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[13].torsional" valueReference="198" description="fraction of the kinetic energy of mode 13 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[13].lateral" valueReference="199" description="fraction of the kinetic energy of mode 13 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[13].axial" valueReference="200" description="fraction of the kinetic energy of mode 13 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[13].tilt" valueReference="201" description="fraction of the kinetic energy of mode 13 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[13].mesh_strain" valueReference="202" description="fraction of the strain energy of mode 13 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[13].bearing_strain" valueReference="203" description="fraction of the strain energy of mode 13 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[13].part" valueReference="204" description="part with the largest share of the kinetic energy of mode 13: 1 = pinion, 2 = compound_1_helix, 3 = compound_1_spur, 4 = compound_2_helix, 5 = compound_2_spur, 6 = bull, 7 = input, 8 = output, 9 = beam" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[14].frequency" valueReference="205" description="natural frequency 14 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[14].torsional" valueReference="206" description="fraction of the kinetic energy of mode 14 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[14].lateral" valueReference="207" description="fraction of the kinetic energy of mode 14 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[14].axial" valueReference="208" description="fraction of the kinetic energy of mode 14 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[14].tilt" valueReference="209" description="fraction of the kinetic energy of mode 14 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[14].mesh_strain" valueReference="210" description="fraction of the strain energy of mode 14 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[14].bearing_strain" valueReference="211" description="fraction of the strain energy of mode 14 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[14].part" valueReference="212" description="part with the largest share of the kinetic energy of mode 14: 1 = pinion, 2 = compound_1_helix, 3 = compound_1_spur, 4 = compound_2_helix, 5 = compound_2_spur, 6 = bull, 7 = input, 8 = output, 9 = beam" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[15].frequency" valueReference="213" description="natural frequency 15 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[15].torsional" valueReference="214" description="fraction of the kinetic energy of mode 15 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[15].lateral" valueReference="215" description="fraction of the kinetic energy of mode 15 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[15].axial" valueReference="216" description="fraction of the kinetic energy of mode 15 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[15].tilt" valueReference="217" description="fraction of the kinetic energy of mode 15 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[15].mesh_strain" valueReference="218" description="fraction of the strain energy of mode 15 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[15].bearing_strain" valueReference="219" description="fraction of the strain energy of mode 15 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[15].part" valueReference="220" description="part with the largest share of the kinetic energy of mode 15: 1 = pinion, 2 = compound_1_helix, 3 = compound_1_spur, 4 = compound_2_helix, 5 = compound_2_spur, 6 = bull, 7 = input, 8 = output, 9 = beam" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[16].frequency" valueReference="221" description="natural frequency 16 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[16].torsional" valueReference="222" description="fraction of the kinetic energy of mode 16 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[16].lateral" valueReference="223" description="fraction of the kinetic energy of mode 16 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[16].axial" valueReference="224" description="fraction of the kinetic energy of mode 16 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[16].tilt" valueReference="225" description="fraction of the kinetic energy of mode 16 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[16].mesh_strain" valueReference="226" description="fraction of the strain energy of mode 16 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[16].bearing_strain" valueReference="227" description="fraction of the strain energy of mode 16 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[16].part" valueReference="228" description="part with the largest share of the kinetic energy of mode 16: 1 = pinion, 2 = compound_1_helix, 3 = compound_1_spur, 4 = compound_2_helix, 5 = compound_2_spur, 6 = bull, 7 = input, 8 = output, 9 = beam" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[17].frequency" valueReference="229" description="natural frequency 17 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[17].torsional" valueReference="230" description="fraction of the kinetic energy of mode 17 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[17].lateral" valueReference="231" description="fraction of the kinetic energy of mode 17 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[17].axial" valueReference="232" description="fraction of the kinetic energy of mode 17 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[17].tilt" valueReference="233" description="fraction of the kinetic energy of mode 17 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[17].mesh_strain" valueReference="234" description="fraction of the strain energy of mode 17 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[17].bearing_strain" valueReference="235" description="fraction of the strain energy of mode 17 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[17].part" valueReference="236" description="part with the largest share of the kinetic energy of mode 17: 1 = pinion, 2 = compound_1_helix, 3 = compound_1_spur, 4 = compound_2_helix, 5 = compound_2_spur, 6 = bull, 7 = input, 8 = output, 9 = beam" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[18].frequency" valueReference="237" description="natural frequency 18 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[18].torsional" valueReference="238" description="fraction of the kinetic energy of mode 18 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[18].lateral" valueReference="239" description="fraction of the kinetic energy of mode 18 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[18].axial" valueReference="240" description="fraction of the kinetic energy of mode 18 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[18].tilt" valueReference="241" description="fraction of the kinetic energy of mode 18 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[18].mesh_strain" valueReference="242" description="fraction of the strain energy of mode 18 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[18].bearing_strain" valueReference="243" description="fraction of the strain energy of mode 18 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[18].part" valueReference="244" description="part with the largest share of the kinetic energy of mode 18: 1 = pinion, 2 = compound_1_helix, 3 = compound_1_spur, 4 = compound_2_helix, 5 = compound_2_spur, 6 = bull, 7 = input, 8 = output, 9 = beam" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[19].frequency" valueReference="245" description="natural frequency 19 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[19].torsional" valueReference="246" description="fraction of the kinetic energy of mode 19 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[19].lateral" valueReference="247" description="fraction of the kinetic energy of mode 19 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[19].axial" valueReference="248" description="fraction of the kinetic energy of mode 19 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[19].tilt" valueReference="249" description="fraction of the kinetic energy of mode 19 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[19].mesh_strain" valueReference="250" description="fraction of the strain energy of mode 19 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[19].bearing_strain" valueReference="251" description="fraction of the strain energy of mode 19 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[19].part" valueReference="252" description="part with the largest share of the kinetic energy of mode 19: 1 = pinion, 2 = compound_1_helix, 3 = compound_1_spur, 4 = compound_2_helix, 5 = compound_2_spur, 6 = bull, 7 = input, 8 = output, 9 = beam" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[20].frequency" valueReference="253" description="natural frequency 20 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[20].torsional" valueReference="254" description="fraction of the kinetic energy of mode 20 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[20].lateral" valueReference="255" description="fraction of the kinetic energy of mode 20 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[20].axial" valueReference="256" description="fraction of the kinetic energy of mode 20 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[20].tilt" valueReference="257" description="fraction of the kinetic energy of mode 20 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[20].mesh_strain" valueReference="258" description="fraction of the strain energy of mode 20 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[20].bearing_strain" valueReference="259" description="fraction of the strain energy of mode 20 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[20].part" valueReference="260" description="part with the largest share of the kinetic energy of mode 20: 1 = pinion, 2 = compound_1_helix, 3 = compound_1_spur, 4 = compound_2_helix, 5 = compound_2_spur, 6 = bull, 7 = input, 8 = output, 9 = beam" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="pinion.base_radius" valueReference="261" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_helix.base_radius" valueReference="262" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_spur.base_radius" valueReference="263" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_helix.base_radius" valueReference="264" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_spur.base_radius" valueReference="265" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="bull.base_radius" valueReference="266" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_1.base_helix_angle" valueReference="267" description="helix angle at the base cylinder" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_1.contact_ratio" valueReference="268" description="total contact ratio eps_alpha + eps_beta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_1.transverse_contact_ratio" valueReference="269" description="transverse contact ratio eps_alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_1.overlap_ratio" valueReference="270" description="overlap ratio eps_beta = b sin(beta) / (pi m_n)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_1.working_pressure_angle" valueReference="271" description="transverse working pressure angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_2.base_helix_angle" valueReference="272" description="helix angle at the base cylinder" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_2.contact_ratio" valueReference="273" description="total contact ratio eps_alpha + eps_beta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_2.transverse_contact_ratio" valueReference="274" description="transverse contact ratio eps_alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_2.overlap_ratio" valueReference="275" description="overlap ratio eps_beta = b sin(beta) / (pi m_n)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_2.working_pressure_angle" valueReference="276" description="transverse working pressure angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_bull.base_helix_angle" valueReference="277" description="helix angle at the base cylinder" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_bull.contact_ratio" valueReference="278" description="total contact ratio eps_alpha + eps_beta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_bull.transverse_contact_ratio" valueReference="279" description="transverse contact ratio eps_alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_bull.overlap_ratio" valueReference="280" description="overlap ratio eps_beta = b sin(beta) / (pi m_n)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_bull.working_pressure_angle" valueReference="281" description="transverse working pressure angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_bull.base_helix_angle" valueReference="282" description="helix angle at the base cylinder" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_bull.contact_ratio" valueReference="283" description="total contact ratio eps_alpha + eps_beta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_bull.transverse_contact_ratio" valueReference="284" description="transverse contact ratio eps_alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_bull.overlap_ratio" valueReference="285" description="overlap ratio eps_beta = b sin(beta) / (pi m_n)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_bull.working_pressure_angle" valueReference="286" description="transverse working pressure angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="pinion.teeth" valueReference="287" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="28"/>
    </ScalarVariable>
    <ScalarVariable name="pinion.normal_module" valueReference="288" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.0025"/>
    </ScalarVariable>
    <ScalarVariable name="pinion.normal_pressure_angle" valueReference="289" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="pinion.helix_angle" valueReference="290" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0.2617993877991494"/>
    </ScalarVariable>
    <ScalarVariable name="pinion.face_width" valueReference="291" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.038"/>
    </ScalarVariable>
    <ScalarVariable name="pinion.profile_shift" valueReference="292" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pinion.addendum_coefficient" valueReference="293" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="pinion.dedendum_coefficient" valueReference="294" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="pinion.mass" valueReference="295" description="mass of the gear&apos;s body, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg" min="1e-6" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="pinion.inertia" valueReference="296" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_helix.teeth" valueReference="297" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="106"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_helix.normal_module" valueReference="298" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.0025"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_helix.normal_pressure_angle" valueReference="299" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_helix.helix_angle" valueReference="300" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0.2617993877991494"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_helix.face_width" valueReference="301" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.038"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_helix.profile_shift" valueReference="302" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_helix.addendum_coefficient" valueReference="303" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_helix.dedendum_coefficient" valueReference="304" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_helix.mass" valueReference="305" description="mass of the gear&apos;s body, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg" min="1e-6" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_helix.inertia" valueReference="306" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_spur.teeth" valueReference="307" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="30"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_spur.normal_module" valueReference="308" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.0035"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_spur.normal_pressure_angle" valueReference="309" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_spur.helix_angle" valueReference="310" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_spur.face_width" valueReference="311" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_spur.profile_shift" valueReference="312" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_spur.addendum_coefficient" valueReference="313" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_spur.dedendum_coefficient" valueReference="314" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_spur.mass" valueReference="315" description="mass of the gear&apos;s body, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg" min="1e-6" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_spur.inertia" valueReference="316" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_helix.teeth" valueReference="317" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="106"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_helix.normal_module" valueReference="318" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.0025"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_helix.normal_pressure_angle" valueReference="319" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_helix.helix_angle" valueReference="320" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0.2617993877991494"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_helix.face_width" valueReference="321" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.038"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_helix.profile_shift" valueReference="322" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_helix.addendum_coefficient" valueReference="323" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_helix.dedendum_coefficient" valueReference="324" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_helix.mass" valueReference="325" description="mass of the gear&apos;s body, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg" min="1e-6" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_helix.inertia" valueReference="326" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_spur.teeth" valueReference="327" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="30"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_spur.normal_module" valueReference="328" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.0035"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_spur.normal_pressure_angle" valueReference="329" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_spur.helix_angle" valueReference="330" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_spur.face_width" valueReference="331" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_spur.profile_shift" valueReference="332" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_spur.addendum_coefficient" valueReference="333" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_spur.dedendum_coefficient" valueReference="334" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_spur.mass" valueReference="335" description="mass of the gear&apos;s body, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg" min="1e-6" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_spur.inertia" valueReference="336" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="bull.teeth" valueReference="337" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="160"/>
    </ScalarVariable>
    <ScalarVariable name="bull.normal_module" valueReference="338" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.0035"/>
    </ScalarVariable>
    <ScalarVariable name="bull.normal_pressure_angle" valueReference="339" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="bull.helix_angle" valueReference="340" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="bull.face_width" valueReference="341" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="bull.profile_shift" valueReference="342" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="bull.addendum_coefficient" valueReference="343" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="bull.dedendum_coefficient" valueReference="344" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="bull.mass" valueReference="345" description="mass of the gear&apos;s body, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg" min="1e-6" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="bull.inertia" valueReference="346" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_bearing.kx" valueReference="347" description="bearing stiffness along x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="5e8"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_bearing.ky" valueReference="348" description="bearing stiffness along y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="5e8"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_bearing.kz" valueReference="349" description="bearing stiffness along z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="2e8"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_bearing.damping_ratio" valueReference="350" description="damping ratio of the bearing springs" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_bearing.drag_torque" valueReference="351" description="load-independent drag torque against the body&apos;s spin" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" max="1e6" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_bearing.friction_coefficient" valueReference="352" description="friction coefficient of the load-dependent loss mu_b |F| d_m / 2" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_bearing.mean_diameter" valueReference="353" description="mean diameter d_m of the bearing (of its rolling elements&apos; pitch circle; 0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_bearing.kx" valueReference="354" description="bearing stiffness along x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="5e8"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_bearing.ky" valueReference="355" description="bearing stiffness along y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="5e8"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_bearing.damping_ratio" valueReference="356" description="damping ratio of the bearing springs" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_bearing.drag_torque" valueReference="357" description="load-independent drag torque against the body&apos;s spin" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" max="1e6" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_bearing.friction_coefficient" valueReference="358" description="friction coefficient of the load-dependent loss mu_b |F| d_m / 2" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_bearing.mean_diameter" valueReference="359" description="mean diameter d_m of the bearing (of its rolling elements&apos; pitch circle; 0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_bearing.kx" valueReference="360" description="bearing stiffness along x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="5e8"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_bearing.ky" valueReference="361" description="bearing stiffness along y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="5e8"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_bearing.damping_ratio" valueReference="362" description="damping ratio of the bearing springs" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_bearing.drag_torque" valueReference="363" description="load-independent drag torque against the body&apos;s spin" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" max="1e6" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_bearing.friction_coefficient" valueReference="364" description="friction coefficient of the load-dependent loss mu_b |F| d_m / 2" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_bearing.mean_diameter" valueReference="365" description="mean diameter d_m of the bearing (of its rolling elements&apos; pitch circle; 0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="bull_bearing.kx" valueReference="366" description="bearing stiffness along x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="bull_bearing.ky" valueReference="367" description="bearing stiffness along y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="bull_bearing.damping_ratio" valueReference="368" description="damping ratio of the bearing springs" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="bull_bearing.drag_torque" valueReference="369" description="load-independent drag torque against the body&apos;s spin" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" max="1e6" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="bull_bearing.friction_coefficient" valueReference="370" description="friction coefficient of the load-dependent loss mu_b |F| d_m / 2" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="bull_bearing.mean_diameter" valueReference="371" description="mean diameter d_m of the bearing (of its rolling elements&apos; pitch circle; 0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_shaft.k" valueReference="372" description="torsional stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="1e-3" max="1e13" start="5e5"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_shaft.damping_ratio" valueReference="373" description="damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_shaft.k" valueReference="374" description="torsional stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="1e-3" max="1e13" start="5e5"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_shaft.damping_ratio" valueReference="375" description="damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_1.installation_angle" valueReference="376" description="direction of the centre line from the driving gear to the driven one (from the design angles; a planet mesh&apos;s from its place in its set)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_1.center_distance" valueReference="377" description="working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear&apos;s pitch radius; a planet&apos;s, its set&apos;s carrier radius)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_1.k_mean" valueReference="378" description="mean normal-plane mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="4e8"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_1.k_scale" valueReference="379" description="scale of the whole mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-9" max="1e6" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_1.ripple_scale" valueReference="380" description="scale of the stiffness ripple about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_1.te_scale" valueReference="381" description="scale of the static-TE variation about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_1.te_amplitude" valueReference="382" description="amplitude of the path error te_amplitude sin(2 pi phi + te_phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_1.te_phase" valueReference="383" description="phase of the path error (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_1.stiffness_cos[1]" valueReference="384" description="cosine amplitude of stiffness harmonic 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-1e14" max="1e14" start="-2.414e7"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_1.stiffness_cos[2]" valueReference="385" description="cosine amplitude of stiffness harmonic 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-1e14" max="1e14" start="1.953e7"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_1.stiffness_cos[3]" valueReference="386" description="cosine amplitude of stiffness harmonic 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-1e14" max="1e14" start="-1.302e7"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_1.stiffness_cos[4]" valueReference="387" description="cosine amplitude of stiffness harmonic 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-1e14" max="1e14" start="6035000"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_1.stiffness_cos[5]" valueReference="388" description="cosine amplitude of stiffness harmonic 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-1e14" max="1e14" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_1.stiffness_cos[6]" valueReference="389" description="cosine amplitude of stiffness harmonic 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-1e14" max="1e14" start="-4024000"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_1.stiffness_cos[7]" valueReference="390" description="cosine amplitude of stiffness harmonic 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-1e14" max="1e14" start="5.58e6"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_1.stiffness_sin[1]" valueReference="391" description="sine amplitude of stiffness harmonic 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-1e14" max="1e14" start="7.43e7"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_1.stiffness_sin[2]" valueReference="392" description="sine amplitude of stiffness harmonic 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-1e14" max="1e14" start="1.419e7"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_1.stiffness_sin[3]" valueReference="393" description="sine amplitude of stiffness harmonic 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-1e14" max="1e14" start="9.46e6"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_1.stiffness_sin[4]" valueReference="394" description="sine amplitude of stiffness harmonic 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-1e14" max="1e14" start="1.858e7"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_1.stiffness_sin[5]" valueReference="395" description="sine amplitude of stiffness harmonic 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-1e14" max="1e14" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_1.stiffness_sin[6]" valueReference="396" description="sine amplitude of stiffness harmonic 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-1e14" max="1e14" start="1.238e7"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_1.stiffness_sin[7]" valueReference="397" description="sine amplitude of stiffness harmonic 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-1e14" max="1e14" start="4054000"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_1.ste_mean" valueReference="398" description="mean static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_1.ste_cos[1]" valueReference="399" description="cosine amplitude of static TE harmonic 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="9.355e-8"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_1.ste_cos[2]" valueReference="400" description="cosine amplitude of static TE harmonic 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="-7.568e-8"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_1.ste_cos[3]" valueReference="401" description="cosine amplitude of static TE harmonic 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="5.046e-8"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_1.ste_cos[4]" valueReference="402" description="cosine amplitude of static TE harmonic 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="-2.339e-8"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_1.ste_cos[5]" valueReference="403" description="cosine amplitude of static TE harmonic 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_1.ste_cos[6]" valueReference="404" description="cosine amplitude of static TE harmonic 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="1.559e-8"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_1.ste_cos[7]" valueReference="405" description="cosine amplitude of static TE harmonic 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="-2.162e-8"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_1.ste_sin[1]" valueReference="406" description="sine amplitude of static TE harmonic 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="-2.879e-7"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_1.ste_sin[2]" valueReference="407" description="sine amplitude of static TE harmonic 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="-5.499e-8"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_1.ste_sin[3]" valueReference="408" description="sine amplitude of static TE harmonic 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="-3.666e-8"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_1.ste_sin[4]" valueReference="409" description="sine amplitude of static TE harmonic 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="-7.198e-8"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_1.ste_sin[5]" valueReference="410" description="sine amplitude of static TE harmonic 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_1.ste_sin[6]" valueReference="411" description="sine amplitude of static TE harmonic 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="-4.799e-8"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_1.ste_sin[7]" valueReference="412" description="sine amplitude of static TE harmonic 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="-1.571e-8"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_1.damping_ratio" valueReference="413" description="mesh damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_1.backlash" valueReference="414" description="clearance between the flanks along the tooth normal (0: always in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_1.friction_coefficient" valueReference="415" description="constant sliding friction coefficient of the teeth (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_1.oil_viscosity" valueReference="416" description="dynamic viscosity of the oil at the contact, for ISO/TR 14179-2&apos;s friction coefficient (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa.s" min="0" max="1e3" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_1.roughness" valueReference="417" description="mean arithmetic roughness Ra of the flanks, for ISO/TR 14179-2&apos;s friction coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_1.lubricant_factor" valueReference="418" description="lubricant factor X_L of ISO/TR 14179-2 (1 mineral oil)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_1.phase" valueReference="419" description="mesh phase offset (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_2.installation_angle" valueReference="420" description="direction of the centre line from the driving gear to the driven one (from the design angles; a planet mesh&apos;s from its place in its set)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_2.center_distance" valueReference="421" description="working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear&apos;s pitch radius; a planet&apos;s, its set&apos;s carrier radius)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_2.k_mean" valueReference="422" description="mean normal-plane mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="4e8"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_2.k_scale" valueReference="423" description="scale of the whole mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-9" max="1e6" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_2.ripple_scale" valueReference="424" description="scale of the stiffness ripple about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_2.te_scale" valueReference="425" description="scale of the static-TE variation about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_2.te_amplitude" valueReference="426" description="amplitude of the path error te_amplitude sin(2 pi phi + te_phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_2.te_phase" valueReference="427" description="phase of the path error (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_2.stiffness_cos[1]" valueReference="428" description="cosine amplitude of stiffness harmonic 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-1e14" max="1e14" start="-2.414e7"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_2.stiffness_cos[2]" valueReference="429" description="cosine amplitude of stiffness harmonic 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-1e14" max="1e14" start="1.953e7"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_2.stiffness_cos[3]" valueReference="430" description="cosine amplitude of stiffness harmonic 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-1e14" max="1e14" start="-1.302e7"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_2.stiffness_cos[4]" valueReference="431" description="cosine amplitude of stiffness harmonic 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-1e14" max="1e14" start="6035000"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_2.stiffness_cos[5]" valueReference="432" description="cosine amplitude of stiffness harmonic 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-1e14" max="1e14" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_2.stiffness_cos[6]" valueReference="433" description="cosine amplitude of stiffness harmonic 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-1e14" max="1e14" start="-4024000"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_2.stiffness_cos[7]" valueReference="434" description="cosine amplitude of stiffness harmonic 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-1e14" max="1e14" start="5.58e6"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_2.stiffness_sin[1]" valueReference="435" description="sine amplitude of stiffness harmonic 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-1e14" max="1e14" start="7.43e7"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_2.stiffness_sin[2]" valueReference="436" description="sine amplitude of stiffness harmonic 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-1e14" max="1e14" start="1.419e7"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_2.stiffness_sin[3]" valueReference="437" description="sine amplitude of stiffness harmonic 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-1e14" max="1e14" start="9.46e6"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_2.stiffness_sin[4]" valueReference="438" description="sine amplitude of stiffness harmonic 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-1e14" max="1e14" start="1.858e7"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_2.stiffness_sin[5]" valueReference="439" description="sine amplitude of stiffness harmonic 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-1e14" max="1e14" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_2.stiffness_sin[6]" valueReference="440" description="sine amplitude of stiffness harmonic 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-1e14" max="1e14" start="1.238e7"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_2.stiffness_sin[7]" valueReference="441" description="sine amplitude of stiffness harmonic 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-1e14" max="1e14" start="4054000"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_2.ste_mean" valueReference="442" description="mean static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_2.ste_cos[1]" valueReference="443" description="cosine amplitude of static TE harmonic 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="9.355e-8"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_2.ste_cos[2]" valueReference="444" description="cosine amplitude of static TE harmonic 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="-7.568e-8"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_2.ste_cos[3]" valueReference="445" description="cosine amplitude of static TE harmonic 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="5.046e-8"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_2.ste_cos[4]" valueReference="446" description="cosine amplitude of static TE harmonic 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="-2.339e-8"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_2.ste_cos[5]" valueReference="447" description="cosine amplitude of static TE harmonic 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_2.ste_cos[6]" valueReference="448" description="cosine amplitude of static TE harmonic 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="1.559e-8"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_2.ste_cos[7]" valueReference="449" description="cosine amplitude of static TE harmonic 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="-2.162e-8"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_2.ste_sin[1]" valueReference="450" description="sine amplitude of static TE harmonic 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="-2.879e-7"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_2.ste_sin[2]" valueReference="451" description="sine amplitude of static TE harmonic 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="-5.499e-8"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_2.ste_sin[3]" valueReference="452" description="sine amplitude of static TE harmonic 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="-3.666e-8"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_2.ste_sin[4]" valueReference="453" description="sine amplitude of static TE harmonic 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="-7.198e-8"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_2.ste_sin[5]" valueReference="454" description="sine amplitude of static TE harmonic 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_2.ste_sin[6]" valueReference="455" description="sine amplitude of static TE harmonic 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="-4.799e-8"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_2.ste_sin[7]" valueReference="456" description="sine amplitude of static TE harmonic 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="-1.571e-8"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_2.damping_ratio" valueReference="457" description="mesh damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_2.backlash" valueReference="458" description="clearance between the flanks along the tooth normal (0: always in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_2.friction_coefficient" valueReference="459" description="constant sliding friction coefficient of the teeth (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_2.oil_viscosity" valueReference="460" description="dynamic viscosity of the oil at the contact, for ISO/TR 14179-2&apos;s friction coefficient (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa.s" min="0" max="1e3" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_2.roughness" valueReference="461" description="mean arithmetic roughness Ra of the flanks, for ISO/TR 14179-2&apos;s friction coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_2.lubricant_factor" valueReference="462" description="lubricant factor X_L of ISO/TR 14179-2 (1 mineral oil)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="pinion_compound_2.phase" valueReference="463" description="mesh phase offset (2 pi = one mesh cycle), from the design angles" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_bull.installation_angle" valueReference="464" description="direction of the centre line from the driving gear to the driven one (from the design angles; a planet mesh&apos;s from its place in its set)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_bull.center_distance" valueReference="465" description="working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear&apos;s pitch radius; a planet&apos;s, its set&apos;s carrier radius)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_bull.k_mean" valueReference="466" description="mean normal-plane mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="5e8"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_bull.k_scale" valueReference="467" description="scale of the whole mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-9" max="1e6" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_bull.ripple_scale" valueReference="468" description="scale of the stiffness ripple about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_bull.te_scale" valueReference="469" description="scale of the static-TE variation about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_bull.te_amplitude" valueReference="470" description="amplitude of the path error te_amplitude sin(2 pi phi + te_phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_bull.te_phase" valueReference="471" description="phase of the path error (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_bull.stiffness_cos[1]" valueReference="472" description="cosine amplitude of stiffness harmonic 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-1e14" max="1e14" start="-3.018e7"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_bull.stiffness_cos[2]" valueReference="473" description="cosine amplitude of stiffness harmonic 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-1e14" max="1e14" start="2.441e7"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_bull.stiffness_cos[3]" valueReference="474" description="cosine amplitude of stiffness harmonic 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-1e14" max="1e14" start="-1.628e7"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_bull.stiffness_cos[4]" valueReference="475" description="cosine amplitude of stiffness harmonic 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-1e14" max="1e14" start="7544000"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_bull.stiffness_cos[5]" valueReference="476" description="cosine amplitude of stiffness harmonic 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-1e14" max="1e14" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_bull.stiffness_cos[6]" valueReference="477" description="cosine amplitude of stiffness harmonic 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-1e14" max="1e14" start="-5.03e6"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_bull.stiffness_cos[7]" valueReference="478" description="cosine amplitude of stiffness harmonic 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-1e14" max="1e14" start="6975000"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_bull.stiffness_sin[1]" valueReference="479" description="sine amplitude of stiffness harmonic 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-1e14" max="1e14" start="9.288e7"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_bull.stiffness_sin[2]" valueReference="480" description="sine amplitude of stiffness harmonic 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-1e14" max="1e14" start="1.774e7"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_bull.stiffness_sin[3]" valueReference="481" description="sine amplitude of stiffness harmonic 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-1e14" max="1e14" start="1.183e7"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_bull.stiffness_sin[4]" valueReference="482" description="sine amplitude of stiffness harmonic 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-1e14" max="1e14" start="2.322e7"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_bull.stiffness_sin[5]" valueReference="483" description="sine amplitude of stiffness harmonic 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-1e14" max="1e14" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_bull.stiffness_sin[6]" valueReference="484" description="sine amplitude of stiffness harmonic 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-1e14" max="1e14" start="1.548e7"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_bull.stiffness_sin[7]" valueReference="485" description="sine amplitude of stiffness harmonic 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-1e14" max="1e14" start="5068000"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_bull.ste_mean" valueReference="486" description="mean static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_bull.ste_cos[1]" valueReference="487" description="cosine amplitude of static TE harmonic 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="9.355e-8"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_bull.ste_cos[2]" valueReference="488" description="cosine amplitude of static TE harmonic 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="-7.568e-8"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_bull.ste_cos[3]" valueReference="489" description="cosine amplitude of static TE harmonic 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="5.046e-8"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_bull.ste_cos[4]" valueReference="490" description="cosine amplitude of static TE harmonic 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="-2.339e-8"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_bull.ste_cos[5]" valueReference="491" description="cosine amplitude of static TE harmonic 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_bull.ste_cos[6]" valueReference="492" description="cosine amplitude of static TE harmonic 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="1.559e-8"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_bull.ste_cos[7]" valueReference="493" description="cosine amplitude of static TE harmonic 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="-2.162e-8"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_bull.ste_sin[1]" valueReference="494" description="sine amplitude of static TE harmonic 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="-2.879e-7"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_bull.ste_sin[2]" valueReference="495" description="sine amplitude of static TE harmonic 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="-5.499e-8"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_bull.ste_sin[3]" valueReference="496" description="sine amplitude of static TE harmonic 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="-3.666e-8"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_bull.ste_sin[4]" valueReference="497" description="sine amplitude of static TE harmonic 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="-7.198e-8"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_bull.ste_sin[5]" valueReference="498" description="sine amplitude of static TE harmonic 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_bull.ste_sin[6]" valueReference="499" description="sine amplitude of static TE harmonic 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="-4.799e-8"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_bull.ste_sin[7]" valueReference="500" description="sine amplitude of static TE harmonic 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="-1.571e-8"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_bull.damping_ratio" valueReference="501" description="mesh damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_bull.backlash" valueReference="502" description="clearance between the flanks along the tooth normal (0: always in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_bull.friction_coefficient" valueReference="503" description="constant sliding friction coefficient of the teeth (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_bull.oil_viscosity" valueReference="504" description="dynamic viscosity of the oil at the contact, for ISO/TR 14179-2&apos;s friction coefficient (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa.s" min="0" max="1e3" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_bull.roughness" valueReference="505" description="mean arithmetic roughness Ra of the flanks, for ISO/TR 14179-2&apos;s friction coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_bull.lubricant_factor" valueReference="506" description="lubricant factor X_L of ISO/TR 14179-2 (1 mineral oil)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="compound_1_bull.phase" valueReference="507" description="mesh phase offset (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_bull.installation_angle" valueReference="508" description="direction of the centre line from the driving gear to the driven one (from the design angles; a planet mesh&apos;s from its place in its set)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_bull.center_distance" valueReference="509" description="working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear&apos;s pitch radius; a planet&apos;s, its set&apos;s carrier radius)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_bull.k_mean" valueReference="510" description="mean normal-plane mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="5e8"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_bull.k_scale" valueReference="511" description="scale of the whole mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-9" max="1e6" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_bull.ripple_scale" valueReference="512" description="scale of the stiffness ripple about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_bull.te_scale" valueReference="513" description="scale of the static-TE variation about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_bull.te_amplitude" valueReference="514" description="amplitude of the path error te_amplitude sin(2 pi phi + te_phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_bull.te_phase" valueReference="515" description="phase of the path error (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_bull.stiffness_cos[1]" valueReference="516" description="cosine amplitude of stiffness harmonic 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-1e14" max="1e14" start="-3.018e7"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_bull.stiffness_cos[2]" valueReference="517" description="cosine amplitude of stiffness harmonic 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-1e14" max="1e14" start="2.441e7"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_bull.stiffness_cos[3]" valueReference="518" description="cosine amplitude of stiffness harmonic 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-1e14" max="1e14" start="-1.628e7"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_bull.stiffness_cos[4]" valueReference="519" description="cosine amplitude of stiffness harmonic 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-1e14" max="1e14" start="7544000"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_bull.stiffness_cos[5]" valueReference="520" description="cosine amplitude of stiffness harmonic 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-1e14" max="1e14" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_bull.stiffness_cos[6]" valueReference="521" description="cosine amplitude of stiffness harmonic 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-1e14" max="1e14" start="-5.03e6"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_bull.stiffness_cos[7]" valueReference="522" description="cosine amplitude of stiffness harmonic 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-1e14" max="1e14" start="6975000"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_bull.stiffness_sin[1]" valueReference="523" description="sine amplitude of stiffness harmonic 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-1e14" max="1e14" start="9.288e7"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_bull.stiffness_sin[2]" valueReference="524" description="sine amplitude of stiffness harmonic 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-1e14" max="1e14" start="1.774e7"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_bull.stiffness_sin[3]" valueReference="525" description="sine amplitude of stiffness harmonic 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-1e14" max="1e14" start="1.183e7"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_bull.stiffness_sin[4]" valueReference="526" description="sine amplitude of stiffness harmonic 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-1e14" max="1e14" start="2.322e7"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_bull.stiffness_sin[5]" valueReference="527" description="sine amplitude of stiffness harmonic 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-1e14" max="1e14" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_bull.stiffness_sin[6]" valueReference="528" description="sine amplitude of stiffness harmonic 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-1e14" max="1e14" start="1.548e7"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_bull.stiffness_sin[7]" valueReference="529" description="sine amplitude of stiffness harmonic 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-1e14" max="1e14" start="5068000"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_bull.ste_mean" valueReference="530" description="mean static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_bull.ste_cos[1]" valueReference="531" description="cosine amplitude of static TE harmonic 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="9.355e-8"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_bull.ste_cos[2]" valueReference="532" description="cosine amplitude of static TE harmonic 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="-7.568e-8"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_bull.ste_cos[3]" valueReference="533" description="cosine amplitude of static TE harmonic 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="5.046e-8"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_bull.ste_cos[4]" valueReference="534" description="cosine amplitude of static TE harmonic 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="-2.339e-8"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_bull.ste_cos[5]" valueReference="535" description="cosine amplitude of static TE harmonic 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_bull.ste_cos[6]" valueReference="536" description="cosine amplitude of static TE harmonic 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="1.559e-8"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_bull.ste_cos[7]" valueReference="537" description="cosine amplitude of static TE harmonic 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="-2.162e-8"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_bull.ste_sin[1]" valueReference="538" description="sine amplitude of static TE harmonic 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="-2.879e-7"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_bull.ste_sin[2]" valueReference="539" description="sine amplitude of static TE harmonic 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="-5.499e-8"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_bull.ste_sin[3]" valueReference="540" description="sine amplitude of static TE harmonic 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="-3.666e-8"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_bull.ste_sin[4]" valueReference="541" description="sine amplitude of static TE harmonic 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="-7.198e-8"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_bull.ste_sin[5]" valueReference="542" description="sine amplitude of static TE harmonic 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_bull.ste_sin[6]" valueReference="543" description="sine amplitude of static TE harmonic 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="-4.799e-8"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_bull.ste_sin[7]" valueReference="544" description="sine amplitude of static TE harmonic 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="-1.571e-8"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_bull.damping_ratio" valueReference="545" description="mesh damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_bull.backlash" valueReference="546" description="clearance between the flanks along the tooth normal (0: always in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_bull.friction_coefficient" valueReference="547" description="constant sliding friction coefficient of the teeth (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_bull.oil_viscosity" valueReference="548" description="dynamic viscosity of the oil at the contact, for ISO/TR 14179-2&apos;s friction coefficient (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa.s" min="0" max="1e3" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_bull.roughness" valueReference="549" description="mean arithmetic roughness Ra of the flanks, for ISO/TR 14179-2&apos;s friction coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_bull.lubricant_factor" valueReference="550" description="lubricant factor X_L of ISO/TR 14179-2 (1 mineral oil)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="compound_2_bull.phase" valueReference="551" description="mesh phase offset (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="input.shaft_k" valueReference="552" description="torsional stiffness of the port shaft" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="1e-3" max="1e13" start="5e4"/>
    </ScalarVariable>
    <ScalarVariable name="input.shaft_damping_ratio" valueReference="553" description="damping ratio of the port shaft" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="output.inertia" valueReference="554" description="inertia of the port node" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-9" max="1e7" start="5"/>
    </ScalarVariable>
    <ScalarVariable name="output.shaft_k" valueReference="555" description="torsional stiffness of the port shaft" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="1e-3" max="1e13" start="2e6"/>
    </ScalarVariable>
    <ScalarVariable name="output.shaft_damping_ratio" valueReference="556" description="damping ratio of the port shaft" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="alpha_1" valueReference="557" description="angle at each compound gear between its centre lines to the pinion and to the bull gear" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="1.1903145498601329"/>
    </ScalarVariable>
    <ScalarVariable name="alpha_2" valueReference="558" description="angle at the bull gear between its centre lines to the two compound gears" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="1.0000736613927508"/>
    </ScalarVariable>
    <ScalarVariable name="alpha_p" valueReference="559" description="angle at the pinion between its centre lines to the two compound gears" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="2.9007372168145755"/>
    </ScalarVariable>
    <ScalarVariable name="mesh_phase_difference" valueReference="560" description="phase of the second helical mesh&apos;s stiffness relative to the first (360 deg = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="beam.arm" valueReference="561" description="distance from the pivot to each beam end" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="beam.k_a" valueReference="562" description="axial spring from the first gear&apos;s body to the beam" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="5e8"/>
    </ScalarVariable>
    <ScalarVariable name="beam.k_b" valueReference="563" description="axial spring from the second gear&apos;s body to the beam" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="5e8"/>
    </ScalarVariable>
    <ScalarVariable name="beam.k_pivot" valueReference="564" description="axial stiffness of the beam pivot" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="beam.mass" valueReference="565" description="beam mass" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="1e-6" max="1e7" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="beam.inertia" valueReference="566" description="beam tilt inertia" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-9" max="1e7" start="5e-3"/>
    </ScalarVariable>
    <ScalarVariable name="beam.damping_ratio" valueReference="567" description="damping ratio of the beam springs" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="solver.tolerance" valueReference="568" description="relative tolerance of the error-controlled integrator" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-14" max="0.01" start="1e-4"/>
    </ScalarVariable>
    <ScalarVariable name="solver.method" valueReference="569" description="integration method: 1 Dormand-Prince 5(4) (explicit, the default), 2 TR-BDF2 (implicit, L-stable: for very stiff bearings), 3 ARK4(3)6L implicit-explicit (the mean-stiffness system implicit: for trains whose stiff modes set the step)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="3" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="input.reaction_torque" valueReference="570" description="torque the train applies through port input to what drives it, -input.torque: the torque input of a torque-driven port of another FMU connected to this one (the OSP port group of input)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" min="-1e10" max="1e10"/>
    </ScalarVariable>
    <ScalarVariable name="output.shaft_torque" valueReference="571" description="torque the shaft of torque-driven port output applies to the train, in the sense of output.torque: the input torque less what the port node&apos;s inertia takes (a motor&apos;s shaft torque)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" min="-1e10" max="1e10"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="2" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="3" dependencies="" dependenciesKind=""/>
      <Unknown index="4" dependencies="" dependenciesKind=""/>
      <Unknown index="6" dependencies="" dependenciesKind=""/>
      <Unknown index="7" dependencies="" dependenciesKind=""/>
      <Unknown index="8" dependencies="" dependenciesKind=""/>
      <Unknown index="9" dependencies="" dependenciesKind=""/>
      <Unknown index="10" dependencies="" dependenciesKind=""/>
      <Unknown index="11" dependencies="" dependenciesKind=""/>
      <Unknown index="12" dependencies="" dependenciesKind=""/>
      <Unknown index="13" dependencies="" dependenciesKind=""/>
      <Unknown index="14" dependencies="" dependenciesKind=""/>
      <Unknown index="15" dependencies="" dependenciesKind=""/>
      <Unknown index="16" dependencies="" dependenciesKind=""/>
      <Unknown index="17" dependencies="" dependenciesKind=""/>
      <Unknown index="18" dependencies="" dependenciesKind=""/>
      <Unknown index="19" dependencies="" dependenciesKind=""/>
      <Unknown index="20" dependencies="" dependenciesKind=""/>
      <Unknown index="21" dependencies="" dependenciesKind=""/>
      <Unknown index="22" dependencies="" dependenciesKind=""/>
      <Unknown index="23" dependencies="" dependenciesKind=""/>
      <Unknown index="24" dependencies="" dependenciesKind=""/>
      <Unknown index="25" dependencies="" dependenciesKind=""/>
      <Unknown index="26" dependencies="" dependenciesKind=""/>
      <Unknown index="27" dependencies="" dependenciesKind=""/>
      <Unknown index="28" dependencies="" dependenciesKind=""/>
      <Unknown index="29" dependencies="" dependenciesKind=""/>
      <Unknown index="30" dependencies="" dependenciesKind=""/>
      <Unknown index="31" dependencies="" dependenciesKind=""/>
      <Unknown index="32" dependencies="" dependenciesKind=""/>
      <Unknown index="33" dependencies="" dependenciesKind=""/>
      <Unknown index="34" dependencies="" dependenciesKind=""/>
      <Unknown index="35" dependencies="" dependenciesKind=""/>
      <Unknown index="36" dependencies="" dependenciesKind=""/>
      <Unknown index="37" dependencies="" dependenciesKind=""/>
      <Unknown index="38" dependencies="" dependenciesKind=""/>
      <Unknown index="39" dependencies="" dependenciesKind=""/>
      <Unknown index="40" dependencies="" dependenciesKind=""/>
      <Unknown index="41" dependencies="" dependenciesKind=""/>
      <Unknown index="42" dependencies="" dependenciesKind=""/>
      <Unknown index="43" dependencies="" dependenciesKind=""/>
      <Unknown index="44" dependencies="" dependenciesKind=""/>
      <Unknown index="45" dependencies="" dependenciesKind=""/>
      <Unknown index="46" dependencies="" dependenciesKind=""/>
      <Unknown index="47" dependencies="" dependenciesKind=""/>
      <Unknown index="48" dependencies="" dependenciesKind=""/>
      <Unknown index="49" dependencies="" dependenciesKind=""/>
      <Unknown index="50" dependencies="" dependenciesKind=""/>
      <Unknown index="51" dependencies="" dependenciesKind=""/>
      <Unknown index="52" dependencies="" dependenciesKind=""/>
      <Unknown index="53" dependencies="" dependenciesKind=""/>
      <Unknown index="54" dependencies="" dependenciesKind=""/>
      <Unknown index="55" dependencies="" dependenciesKind=""/>
      <Unknown index="56" dependencies="" dependenciesKind=""/>
      <Unknown index="57" dependencies="" dependenciesKind=""/>
      <Unknown index="58" dependencies="" dependenciesKind=""/>
      <Unknown index="59" dependencies="" dependenciesKind=""/>
      <Unknown index="60" dependencies="" dependenciesKind=""/>
      <Unknown index="61" dependencies="" dependenciesKind=""/>
      <Unknown index="62" dependencies="" dependenciesKind=""/>
      <Unknown index="63" dependencies="" dependenciesKind=""/>
      <Unknown index="64" dependencies="" dependenciesKind=""/>
      <Unknown index="65" dependencies="" dependenciesKind=""/>
      <Unknown index="66" dependencies="" dependenciesKind=""/>
      <Unknown index="67" dependencies="" dependenciesKind=""/>
      <Unknown index="68" dependencies="" dependenciesKind=""/>
      <Unknown index="69" dependencies="" dependenciesKind=""/>
      <Unknown index="70" dependencies="" dependenciesKind=""/>
      <Unknown index="71" dependencies="" dependenciesKind=""/>
      <Unknown index="72" dependencies="" dependenciesKind=""/>
      <Unknown index="73" dependencies="" dependenciesKind=""/>
      <Unknown index="74" dependencies="" dependenciesKind=""/>
      <Unknown index="75" dependencies="" dependenciesKind=""/>
      <Unknown index="76" dependencies="" dependenciesKind=""/>
      <Unknown index="77" dependencies="" dependenciesKind=""/>
      <Unknown index="78" dependencies="" dependenciesKind=""/>
      <Unknown index="79" dependencies="" dependenciesKind=""/>
      <Unknown index="80" dependencies="" dependenciesKind=""/>
      <Unknown index="81" dependencies="" dependenciesKind=""/>
      <Unknown index="82" dependencies="" dependenciesKind=""/>
      <Unknown index="83" dependencies="" dependenciesKind=""/>
      <Unknown index="84" dependencies="" dependenciesKind=""/>
      <Unknown index="85" dependencies="" dependenciesKind=""/>
      <Unknown index="86" dependencies="" dependenciesKind=""/>
      <Unknown index="87" dependencies="" dependenciesKind=""/>
      <Unknown index="88" dependencies="" dependenciesKind=""/>
      <Unknown index="89" dependencies="" dependenciesKind=""/>
      <Unknown index="90" dependencies="" dependenciesKind=""/>
      <Unknown index="91" dependencies="" dependenciesKind=""/>
      <Unknown index="92" dependencies="" dependenciesKind=""/>
      <Unknown index="93" dependencies="" dependenciesKind=""/>
      <Unknown index="94" dependencies="" dependenciesKind=""/>
      <Unknown index="95" dependencies="" dependenciesKind=""/>
      <Unknown index="96" dependencies="" dependenciesKind=""/>
      <Unknown index="97" dependencies="" dependenciesKind=""/>
      <Unknown index="98" dependencies="" dependenciesKind=""/>
      <Unknown index="99" dependencies="" dependenciesKind=""/>
      <Unknown index="100" dependencies="" dependenciesKind=""/>
      <Unknown index="101" dependencies="" dependenciesKind=""/>
      <Unknown index="571" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="572" dependencies="" dependenciesKind=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="2" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="3" dependencies="" dependenciesKind=""/>
      <Unknown index="4" dependencies="" dependenciesKind=""/>
      <Unknown index="6" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="7" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="8" dependencies="" dependenciesKind=""/>
      <Unknown index="9" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="10" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="11" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="12" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="13" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="14" dependencies="" dependenciesKind=""/>
      <Unknown index="15" dependencies="" dependenciesKind=""/>
      <Unknown index="16" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="17" dependencies="" dependenciesKind=""/>
      <Unknown index="18" dependencies="" dependenciesKind=""/>
      <Unknown index="19" dependencies="" dependenciesKind=""/>
      <Unknown index="20" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="21" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="22" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="23" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="24" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="25" dependencies="" dependenciesKind=""/>
      <Unknown index="26" dependencies="" dependenciesKind=""/>
      <Unknown index="27" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="28" dependencies="" dependenciesKind=""/>
      <Unknown index="29" dependencies="" dependenciesKind=""/>
      <Unknown index="30" dependencies="" dependenciesKind=""/>
      <Unknown index="31" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="32" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="33" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="34" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="35" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="36" dependencies="" dependenciesKind=""/>
      <Unknown index="37" dependencies="" dependenciesKind=""/>
      <Unknown index="38" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="39" dependencies="" dependenciesKind=""/>
      <Unknown index="40" dependencies="" dependenciesKind=""/>
      <Unknown index="41" dependencies="" dependenciesKind=""/>
      <Unknown index="42" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="43" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="44" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="45" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="46" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="47" dependencies="" dependenciesKind=""/>
      <Unknown index="48" dependencies="" dependenciesKind=""/>
      <Unknown index="49" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="50" dependencies="" dependenciesKind=""/>
      <Unknown index="51" dependencies="" dependenciesKind=""/>
      <Unknown index="52" dependencies="" dependenciesKind=""/>
      <Unknown index="53" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="54" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="55" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="56" dependencies="" dependenciesKind=""/>
      <Unknown index="57" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="58" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="59" dependencies="" dependenciesKind=""/>
      <Unknown index="60" dependencies="" dependenciesKind=""/>
      <Unknown index="61" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="62" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="63" dependencies="" dependenciesKind=""/>
      <Unknown index="64" dependencies="" dependenciesKind=""/>
      <Unknown index="65" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="66" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="67" dependencies="" dependenciesKind=""/>
      <Unknown index="68" dependencies="" dependenciesKind=""/>
      <Unknown index="69" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="70" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="71" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="72" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="73" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="74" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="75" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="76" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="77" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="78" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="79" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="80" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="81" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="82" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="83" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="84" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="85" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="86" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="87" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="88" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="89" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="90" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="91" dependencies="" dependenciesKind=""/>
      <Unknown index="92" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="93" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="94" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="95" dependencies="" dependenciesKind=""/>
      <Unknown index="96" dependencies="" dependenciesKind=""/>
      <Unknown index="97" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="98" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="99" dependencies="" dependenciesKind=""/>
      <Unknown index="100" dependencies="" dependenciesKind=""/>
      <Unknown index="101" dependencies="" dependenciesKind=""/>
      <Unknown index="102" dependencies="" dependenciesKind=""/>
      <Unknown index="103" dependencies="" dependenciesKind=""/>
      <Unknown index="104" dependencies="" dependenciesKind=""/>
      <Unknown index="105" dependencies="" dependenciesKind=""/>
      <Unknown index="106" dependencies="" dependenciesKind=""/>
      <Unknown index="107" dependencies="" dependenciesKind=""/>
      <Unknown index="108" dependencies="" dependenciesKind=""/>
      <Unknown index="109" dependencies="" dependenciesKind=""/>
      <Unknown index="110" dependencies="" dependenciesKind=""/>
      <Unknown index="111" dependencies="" dependenciesKind=""/>
      <Unknown index="112" dependencies="" dependenciesKind=""/>
      <Unknown index="113" dependencies="" dependenciesKind=""/>
      <Unknown index="114" dependencies="" dependenciesKind=""/>
      <Unknown index="115" dependencies="" dependenciesKind=""/>
      <Unknown index="116" dependencies="" dependenciesKind=""/>
      <Unknown index="117" dependencies="" dependenciesKind=""/>
      <Unknown index="118" dependencies="" dependenciesKind=""/>
      <Unknown index="119" dependencies="" dependenciesKind=""/>
      <Unknown index="120" dependencies="" dependenciesKind=""/>
      <Unknown index="121" dependencies="" dependenciesKind=""/>
      <Unknown index="122" dependencies="" dependenciesKind=""/>
      <Unknown index="123" dependencies="" dependenciesKind=""/>
      <Unknown index="124" dependencies="" dependenciesKind=""/>
      <Unknown index="125" dependencies="" dependenciesKind=""/>
      <Unknown index="126" dependencies="" dependenciesKind=""/>
      <Unknown index="127" dependencies="" dependenciesKind=""/>
      <Unknown index="128" dependencies="" dependenciesKind=""/>
      <Unknown index="129" dependencies="" dependenciesKind=""/>
      <Unknown index="130" dependencies="" dependenciesKind=""/>
      <Unknown index="131" dependencies="" dependenciesKind=""/>
      <Unknown index="132" dependencies="" dependenciesKind=""/>
      <Unknown index="133" dependencies="" dependenciesKind=""/>
      <Unknown index="134" dependencies="" dependenciesKind=""/>
      <Unknown index="135" dependencies="" dependenciesKind=""/>
      <Unknown index="136" dependencies="" dependenciesKind=""/>
      <Unknown index="137" dependencies="" dependenciesKind=""/>
      <Unknown index="138" dependencies="" dependenciesKind=""/>
      <Unknown index="139" dependencies="" dependenciesKind=""/>
      <Unknown index="140" dependencies="" dependenciesKind=""/>
      <Unknown index="141" dependencies="" dependenciesKind=""/>
      <Unknown index="142" dependencies="" dependenciesKind=""/>
      <Unknown index="143" dependencies="" dependenciesKind=""/>
      <Unknown index="144" dependencies="" dependenciesKind=""/>
      <Unknown index="145" dependencies="" dependenciesKind=""/>
      <Unknown index="146" dependencies="" dependenciesKind=""/>
      <Unknown index="147" dependencies="" dependenciesKind=""/>
      <Unknown index="148" dependencies="" dependenciesKind=""/>
      <Unknown index="149" dependencies="" dependenciesKind=""/>
      <Unknown index="150" dependencies="" dependenciesKind=""/>
      <Unknown index="151" dependencies="" dependenciesKind=""/>
      <Unknown index="152" dependencies="" dependenciesKind=""/>
      <Unknown index="153" dependencies="" dependenciesKind=""/>
      <Unknown index="154" dependencies="" dependenciesKind=""/>
      <Unknown index="155" dependencies="" dependenciesKind=""/>
      <Unknown index="156" dependencies="" dependenciesKind=""/>
      <Unknown index="157" dependencies="" dependenciesKind=""/>
      <Unknown index="158" dependencies="" dependenciesKind=""/>
      <Unknown index="159" dependencies="" dependenciesKind=""/>
      <Unknown index="160" dependencies="" dependenciesKind=""/>
      <Unknown index="161" dependencies="" dependenciesKind=""/>
      <Unknown index="162" dependencies="" dependenciesKind=""/>
      <Unknown index="163" dependencies="" dependenciesKind=""/>
      <Unknown index="164" dependencies="" dependenciesKind=""/>
      <Unknown index="165" dependencies="" dependenciesKind=""/>
      <Unknown index="166" dependencies="" dependenciesKind=""/>
      <Unknown index="167" dependencies="" dependenciesKind=""/>
      <Unknown index="168" dependencies="" dependenciesKind=""/>
      <Unknown index="169" dependencies="" dependenciesKind=""/>
      <Unknown index="170" dependencies="" dependenciesKind=""/>
      <Unknown index="171" dependencies="" dependenciesKind=""/>
      <Unknown index="172" dependencies="" dependenciesKind=""/>
      <Unknown index="173" dependencies="" dependenciesKind=""/>
      <Unknown index="174" dependencies="" dependenciesKind=""/>
      <Unknown index="175" dependencies="" dependenciesKind=""/>
      <Unknown index="176" dependencies="" dependenciesKind=""/>
      <Unknown index="177" dependencies="" dependenciesKind=""/>
      <Unknown index="178" dependencies="" dependenciesKind=""/>
      <Unknown index="179" dependencies="" dependenciesKind=""/>
      <Unknown index="180" dependencies="" dependenciesKind=""/>
      <Unknown index="181" dependencies="" dependenciesKind=""/>
      <Unknown index="182" dependencies="" dependenciesKind=""/>
      <Unknown index="183" dependencies="" dependenciesKind=""/>
      <Unknown index="184" dependencies="" dependenciesKind=""/>
      <Unknown index="185" dependencies="" dependenciesKind=""/>
      <Unknown index="186" dependencies="" dependenciesKind=""/>
      <Unknown index="187" dependencies="" dependenciesKind=""/>
      <Unknown index="188" dependencies="" dependenciesKind=""/>
      <Unknown index="189" dependencies="" dependenciesKind=""/>
      <Unknown index="190" dependencies="" dependenciesKind=""/>
      <Unknown index="191" dependencies="" dependenciesKind=""/>
      <Unknown index="192" dependencies="" dependenciesKind=""/>
      <Unknown index="193" dependencies="" dependenciesKind=""/>
      <Unknown index="194" dependencies="" dependenciesKind=""/>
      <Unknown index="195" dependencies="" dependenciesKind=""/>
      <Unknown index="196" dependencies="" dependenciesKind=""/>
      <Unknown index="197" dependencies="" dependenciesKind=""/>
      <Unknown index="198" dependencies="" dependenciesKind=""/>
      <Unknown index="199" dependencies="" dependenciesKind=""/>
      <Unknown index="200" dependencies="" dependenciesKind=""/>
      <Unknown index="201" dependencies="" dependenciesKind=""/>
      <Unknown index="202" dependencies="" dependenciesKind=""/>
      <Unknown index="203" dependencies="" dependenciesKind=""/>
      <Unknown index="204" dependencies="" dependenciesKind=""/>
      <Unknown index="205" dependencies="" dependenciesKind=""/>
      <Unknown index="206" dependencies="" dependenciesKind=""/>
      <Unknown index="207" dependencies="" dependenciesKind=""/>
      <Unknown index="208" dependencies="" dependenciesKind=""/>
      <Unknown index="209" dependencies="" dependenciesKind=""/>
      <Unknown index="210" dependencies="" dependenciesKind=""/>
      <Unknown index="211" dependencies="" dependenciesKind=""/>
      <Unknown index="212" dependencies="" dependenciesKind=""/>
      <Unknown index="213" dependencies="" dependenciesKind=""/>
      <Unknown index="214" dependencies="" dependenciesKind=""/>
      <Unknown index="215" dependencies="" dependenciesKind=""/>
      <Unknown index="216" dependencies="" dependenciesKind=""/>
      <Unknown index="217" dependencies="" dependenciesKind=""/>
      <Unknown index="218" dependencies="" dependenciesKind=""/>
      <Unknown index="219" dependencies="" dependenciesKind=""/>
      <Unknown index="220" dependencies="" dependenciesKind=""/>
      <Unknown index="221" dependencies="" dependenciesKind=""/>
      <Unknown index="222" dependencies="" dependenciesKind=""/>
      <Unknown index="223" dependencies="" dependenciesKind=""/>
      <Unknown index="224" dependencies="" dependenciesKind=""/>
      <Unknown index="225" dependencies="" dependenciesKind=""/>
      <Unknown index="226" dependencies="" dependenciesKind=""/>
      <Unknown index="227" dependencies="" dependenciesKind=""/>
      <Unknown index="228" dependencies="" dependenciesKind=""/>
      <Unknown index="229" dependencies="" dependenciesKind=""/>
      <Unknown index="230" dependencies="" dependenciesKind=""/>
      <Unknown index="231" dependencies="" dependenciesKind=""/>
      <Unknown index="232" dependencies="" dependenciesKind=""/>
      <Unknown index="233" dependencies="" dependenciesKind=""/>
      <Unknown index="234" dependencies="" dependenciesKind=""/>
      <Unknown index="235" dependencies="" dependenciesKind=""/>
      <Unknown index="236" dependencies="" dependenciesKind=""/>
      <Unknown index="237" dependencies="" dependenciesKind=""/>
      <Unknown index="238" dependencies="" dependenciesKind=""/>
      <Unknown index="239" dependencies="" dependenciesKind=""/>
      <Unknown index="240" dependencies="" dependenciesKind=""/>
      <Unknown index="241" dependencies="" dependenciesKind=""/>
      <Unknown index="242" dependencies="" dependenciesKind=""/>
      <Unknown index="243" dependencies="" dependenciesKind=""/>
      <Unknown index="244" dependencies="" dependenciesKind=""/>
      <Unknown index="245" dependencies="" dependenciesKind=""/>
      <Unknown index="246" dependencies="" dependenciesKind=""/>
      <Unknown index="247" dependencies="" dependenciesKind=""/>
      <Unknown index="248" dependencies="" dependenciesKind=""/>
      <Unknown index="249" dependencies="" dependenciesKind=""/>
      <Unknown index="250" dependencies="" dependenciesKind=""/>
      <Unknown index="251" dependencies="" dependenciesKind=""/>
      <Unknown index="252" dependencies="" dependenciesKind=""/>
      <Unknown index="253" dependencies="" dependenciesKind=""/>
      <Unknown index="254" dependencies="" dependenciesKind=""/>
      <Unknown index="255" dependencies="" dependenciesKind=""/>
      <Unknown index="256" dependencies="" dependenciesKind=""/>
      <Unknown index="257" dependencies="" dependenciesKind=""/>
      <Unknown index="258" dependencies="" dependenciesKind=""/>
      <Unknown index="259" dependencies="" dependenciesKind=""/>
      <Unknown index="260" dependencies="" dependenciesKind=""/>
      <Unknown index="261" dependencies="" dependenciesKind=""/>
      <Unknown index="262" dependencies="" dependenciesKind=""/>
      <Unknown index="263" dependencies="" dependenciesKind=""/>
      <Unknown index="264" dependencies="" dependenciesKind=""/>
      <Unknown index="265" dependencies="" dependenciesKind=""/>
      <Unknown index="266" dependencies="" dependenciesKind=""/>
      <Unknown index="267" dependencies="" dependenciesKind=""/>
      <Unknown index="268" dependencies="" dependenciesKind=""/>
      <Unknown index="269" dependencies="" dependenciesKind=""/>
      <Unknown index="270" dependencies="" dependenciesKind=""/>
      <Unknown index="271" dependencies="" dependenciesKind=""/>
      <Unknown index="272" dependencies="" dependenciesKind=""/>
      <Unknown index="273" dependencies="" dependenciesKind=""/>
      <Unknown index="274" dependencies="" dependenciesKind=""/>
      <Unknown index="275" dependencies="" dependenciesKind=""/>
      <Unknown index="276" dependencies="" dependenciesKind=""/>
      <Unknown index="277" dependencies="" dependenciesKind=""/>
      <Unknown index="278" dependencies="" dependenciesKind=""/>
      <Unknown index="279" dependencies="" dependenciesKind=""/>
      <Unknown index="280" dependencies="" dependenciesKind=""/>
      <Unknown index="281" dependencies="" dependenciesKind=""/>
      <Unknown index="282" dependencies="" dependenciesKind=""/>
      <Unknown index="283" dependencies="" dependenciesKind=""/>
      <Unknown index="284" dependencies="" dependenciesKind=""/>
      <Unknown index="285" dependencies="" dependenciesKind=""/>
      <Unknown index="286" dependencies="" dependenciesKind=""/>
      <Unknown index="287" dependencies="" dependenciesKind=""/>
      <Unknown index="296" dependencies="" dependenciesKind=""/>
      <Unknown index="297" dependencies="" dependenciesKind=""/>
      <Unknown index="306" dependencies="" dependenciesKind=""/>
      <Unknown index="307" dependencies="" dependenciesKind=""/>
      <Unknown index="316" dependencies="" dependenciesKind=""/>
      <Unknown index="317" dependencies="" dependenciesKind=""/>
      <Unknown index="326" dependencies="" dependenciesKind=""/>
      <Unknown index="327" dependencies="" dependenciesKind=""/>
      <Unknown index="336" dependencies="" dependenciesKind=""/>
      <Unknown index="337" dependencies="" dependenciesKind=""/>
      <Unknown index="346" dependencies="" dependenciesKind=""/>
      <Unknown index="347" dependencies="" dependenciesKind=""/>
      <Unknown index="377" dependencies="" dependenciesKind=""/>
      <Unknown index="378" dependencies="" dependenciesKind=""/>
      <Unknown index="421" dependencies="" dependenciesKind=""/>
      <Unknown index="422" dependencies="" dependenciesKind=""/>
      <Unknown index="464" dependencies="" dependenciesKind=""/>
      <Unknown index="465" dependencies="" dependenciesKind=""/>
      <Unknown index="466" dependencies="" dependenciesKind=""/>
      <Unknown index="509" dependencies="" dependenciesKind=""/>
      <Unknown index="510" dependencies="" dependenciesKind=""/>
      <Unknown index="571" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="572" dependencies="5" dependenciesKind="dependent"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
